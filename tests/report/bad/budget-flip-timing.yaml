# expect: 5:1: expected at most 1e+09 RK4 steps per experiment (about a minute and 1 GiB on two cores), got an estimated 8.4e+10 from 'rk4_steps', 'samples'
# Every distance keeps all 1.4e7 steps of its RK4 run: 1000 of them take many minutes.
kind: flip_timing
samples: 1000
rk4_steps: 1e7
