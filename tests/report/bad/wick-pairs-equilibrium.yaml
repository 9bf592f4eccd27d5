# expect: 4:43: expected row 1 to be a bound periodic motion of regime 'double_well_inside' ((+1,-1), -1/2 < epsilon < 0 (inside one well)), got the resting equilibrium of (+1,-1) at epsilon = -0.5 (nothing moves)
kind: wick_pairs
rows:
  - {regime: double_well_inside, epsilon: -0.5}
