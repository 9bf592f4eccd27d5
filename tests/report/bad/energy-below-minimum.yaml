# expect: 6:14: expected case 1 to have an energy at least the minimum of U, -0.5, got epsilon = -0.75 (below the minimum
kind: validation
cases:
  - sigma: 1
    gamma: -1
    epsilon: -0.75
