# expect: 12:18: expected 'animation_width' to be even for mp4 (H.264 in yuv420p halves the chroma planes), got 961
kind: inertia_modulation
rows:
  - sweep: rods
    moments: [5, 4, 2]
    axis: 2
    mass: 0.5
    omega: [1, 0.02, 0.03]
    t_end: 10
    schedule: [{t0: 2, t1: 6, p0: 0, p1: 1, ramp: cosine}]
animation: [mp4]
animation_width: 961
