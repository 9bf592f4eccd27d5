# expect: 4:41: expected row 1 to be a bound periodic motion of regime 'double_well_over' ((+1,-1), epsilon > 0 (over the barrier)), got the separatrix of (+1,-1) at epsilon = 0
kind: wick_pairs
rows:
  - {regime: double_well_over, epsilon: 0}
