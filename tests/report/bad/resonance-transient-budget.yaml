# expect: 8:1: expected at most 1e+09 RK4 steps per experiment
kind: resonance
body: {C1: 1, T: 16}
zeta: 1e-4
drives:
  - {drive: rate, axes: [3]}
  - {drive: rate, axes: [2]}
rk4: [0.2]
