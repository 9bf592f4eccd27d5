# expect: 5:37: expected row 2 to be a bound periodic motion of regime 'barrier_well' ((-1,+1), 0 < epsilon < 1/2 (between the barriers)), got the separatrix of (-1,+1) at epsilon = 0.5
kind: wick_pairs
rows:
  - {regime: single_well, epsilon: 1}
  - {regime: barrier_well, epsilon: 0.5}
