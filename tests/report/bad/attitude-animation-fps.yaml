# expect: 8:16: expected 'animation_fps' to be an integer from 1 to 60, got 0
kind: attitude
bodies:
  - t_handle:
      handle: {mass: 0.1, radius: 0.01, length: 0.1}
      shaft: {mass: 0.1, radius: 0.01, length: 0.06}
    omega: [5, 0.01, 0.01]
animation_fps: 0
