# expect: 4:36: expected row 1 to be a bound periodic motion of regime 'single_well' ((+1,+1), epsilon > 0), got epsilon = -1 below the minimum of V, 0 (no motion has it)
kind: wick_pairs
rows:
  - {regime: single_well, epsilon: -1}
