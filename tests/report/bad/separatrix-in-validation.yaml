# expect: 4:36: expected case 1 to be a periodic motion, got the separatrix of (+1,-1) at epsilon = 0 (not periodic: use kind 'separatrix')
kind: validation
cases:
  - {sigma: 1, gamma: -1, epsilon: 0}
