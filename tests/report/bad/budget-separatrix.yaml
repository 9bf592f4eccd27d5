# expect: 6:1: expected at most 1e+09 RK4 steps per experiment
kind: separatrix
cases:
  - {sigma: 1, gamma: -1}
  - {sigma: -1, gamma: 1}
t_end: 1000
dt: 1e-6
