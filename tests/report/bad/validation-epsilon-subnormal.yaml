# expect: 4:36: expected case 1 to be a motion the core can compute, got quartic::core::spectral_params: the motion at E = 4.9406564584124654e-324
kind: validation
cases:
  - {sigma: 1, gamma: -1, epsilon: 5e-324}
