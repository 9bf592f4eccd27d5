kind: wick_pairs
rows:
  - {regime: single_well, epsilon: 1e-300}
