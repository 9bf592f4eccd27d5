{kind: validation, tolerance: 1e999, cases: [{sigma: 1, gamma: -1, epsilon: -5e-324}]}
