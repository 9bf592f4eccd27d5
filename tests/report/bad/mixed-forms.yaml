# expect: 4:5: expected either sigma, gamma (backbone) or c4, c2 (physical) in case 1, got both
kind: validation
cases:
  - {sigma: 1, gamma: 1, c4: 0.5, energy: 1}
