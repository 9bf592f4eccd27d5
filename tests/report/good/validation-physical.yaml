# Cases in physical units (eq:quartic_physical) and from arbitrary initial states.
kind: validation
size: [8, 5]
dpi: 100
tolerance: 1e-7
periods: 2.5
samples: 200
markers: 0
dt: 1e-3
columns: 2
cases:
  - c4: 2
    c2: -3
    energy: -0.5
  - {c4: 1, c2: -1, x0: 1, v0: 0.5}
  - {sigma: -1, gamma: 1, x0: 0.5, v0: -0.25, label: inside the barriers}
  - {c4: 0, c2: 2, energy: 1}
