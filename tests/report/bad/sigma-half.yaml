# expect: 4:13: expected 'sigma' of case 1 to be -1, 0 or 1, got 0.5
kind: separatrix
cases:
  - {sigma: 0.5, gamma: -1}
