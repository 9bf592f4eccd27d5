# expect: 4:13: expected 'sigma' of case 1 to be -1, 0 or 1, got 2
kind: validation
cases:
  - {sigma: 2, gamma: 1, epsilon: 0.5}
