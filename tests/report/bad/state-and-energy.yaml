# expect: 4:5: expected either 'epsilon' or x0, v0 in case 1, got both
kind: validation
cases:
  - {sigma: 1, gamma: 1, epsilon: 0.5, x0: 1, v0: 0}
