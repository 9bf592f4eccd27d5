# expect: 11:17: expected 'view_times' of row 1 to be increasing [t_a < t_b < t_c], got [1, 8, 4]
kind: inertia_modulation
rows:
  - sweep: rods
    moments: [5, 4, 2]
    axis: 2
    mass: 0.5
    omega: [1, 0.02, 0.03]
    t_end: 10
    schedule: [{t0: 2, t1: 6, p0: 0, p1: 1, ramp: cosine}]
    view_times: [1, 8, 4]
