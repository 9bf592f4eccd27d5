kind: resonance
body: {C1: 1, T: 16}
drives:
  - {drive: rate, axes: [1]}
rk4: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
