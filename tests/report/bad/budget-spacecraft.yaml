# expect: 7:1: expected at most 1e+09 RK4 steps per experiment (about a minute and 1 GiB on two cores), got an estimated 2.06e+09 from 'rk4_steps', 'periods', 'columns'
kind: spacecraft
columns:
  - {C1: 1, T: 8}
  - {C1: 1, T: 16}
periods: 100
rk4_steps: 1e7
