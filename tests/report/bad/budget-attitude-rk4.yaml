# expect: 5:1: expected at most 1e+09 RK4 steps per experiment
kind: attitude
bodies:
  - {moments: [3, 2, 1], omega: [0.1, 0.05, -0.07]}
periods: 20
dt: 1e-6
