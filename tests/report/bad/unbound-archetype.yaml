# expect: 4:37: expected case 1 to be a bound periodic motion, got unbound motion: (-1,-1) has no bound motion
kind: validation
cases:
  - {sigma: -1, gamma: -1, epsilon: 0.5}
