# expect: 5:5: expected 'dt' to be a number from 1e-06 to 0.1, got 1e-9
kind: separatrix
cases:
  - {c4: -0.5, c2: 1}
dt: 1e-9
