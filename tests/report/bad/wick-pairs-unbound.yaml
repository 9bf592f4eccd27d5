# expect: 4:37: expected row 1 to be a bound periodic motion of regime 'barrier_well' ((-1,+1), 0 < epsilon < 1/2 (between the barriers)), got unbound motion of (-1,+1) at epsilon = 0.7
kind: wick_pairs
rows:
  - {regime: barrier_well, epsilon: 0.7}
