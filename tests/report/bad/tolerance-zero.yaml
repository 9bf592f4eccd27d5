# expect: 3:12: expected 'tolerance' to be a number above 0 and at most 1, got 0
kind: validation
tolerance: 0
cases:
  - {sigma: 1, gamma: 0, epsilon: 0.5}
