# expect: 4:14: expected 'regime' of row 1 to be one of single_well, pure_quartic, double_well_over, double_well_inside, barrier_well, harmonic, got 'double_wel_over' (did you mean 'double_well_over'?)
kind: wick_pairs
rows:
  - {regime: double_wel_over, epsilon: 0.3}
