# expect: 4:37: expected case 1 to be a motion the core can compute, got its RK4 step is dt = -nan
kind: validation
cases:
  - {c4: 1e308, c2: -1e308, energy: 1e308}
