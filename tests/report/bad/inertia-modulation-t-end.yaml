# expect: 9:12: expected 't_end' of row 1 to be after the last segment's t1 = 6 (the torque-free motion after it is checked), got 5
kind: inertia_modulation
rows:
  - sweep: rods
    moments: [5, 4, 2]
    axis: 2
    mass: 0.5
    omega: [1, 0.02, 0.03]
    t_end: 5
    schedule: [{t0: 2, t1: 6, p0: 0, p1: 1, ramp: cosine}]
