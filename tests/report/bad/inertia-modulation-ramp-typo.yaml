# expect: 9:51: expected 'ramp' of segment 1
kind: inertia_modulation
rows:
  - sweep: moving_mass
    moments: [5, 4, 2]
    axis: 3
    mass: 0.5
    omega: [1, 0.02, 0.03]
    schedule: [{t0: 2, t1: 6, p0: 0, p1: 1, ramp: smoothstp}]
    t_end: 20
