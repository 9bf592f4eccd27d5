# expect: 4:27: expected 'epsilon' with sigma, gamma in case 1, got 'energy'
kind: validation
cases:
  - {sigma: 1, gamma: -1, energy: -0.25}
