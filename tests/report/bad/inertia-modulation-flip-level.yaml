# expect: 3:13: expected 'flip_level' to be a number from 0.05 to 0.99, got 1.5
kind: inertia_modulation
flip_level: 1.5
rows:
  - sweep: rods
    moments: [5, 4, 2]
    axis: 2
    mass: 0.5
    omega: [1, 0.02, 0.03]
    t_end: 10
    schedule: [{t0: 2, t1: 6, p0: 0, p1: 1, ramp: cosine}]
