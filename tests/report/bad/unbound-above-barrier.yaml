# expect: 5:36: expected case 2 to be a bound periodic motion, got unbound motion: (-1,+1) above the barrier energy 0.5 (epsilon = 0.7)
kind: validation
cases:
  - {sigma: -1, gamma: 1, epsilon: 0.25}
  - {sigma: -1, gamma: 1, epsilon: 0.7}
