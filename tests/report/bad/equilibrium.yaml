# expect: 4:36: expected case 1 to be a periodic motion, got the resting equilibrium at the minimum of U, epsilon = -0.5
kind: validation
cases:
  - {sigma: 1, gamma: -1, epsilon: -0.5}
