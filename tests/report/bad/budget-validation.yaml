# expect: 6:1: expected at most 1e+09 RK4 steps per experiment
kind: validation
cases:
  - {sigma: 1, gamma: -1, epsilon: -0.25}
  - {sigma: 1, gamma: 1, epsilon: 1}
periods: 100
dt: 1e-6
