# expect: 4:26: expected each key once, got 'sigma' again (first given at line 4)
kind: validation
cases:
  - {sigma: 1, gamma: 1, sigma: -1, epsilon: 0.5}
