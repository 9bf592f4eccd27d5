# expect: 8:18: expected 'animation_width' to be an integer from 64 to 3840, got 10000
kind: attitude
bodies:
  - t_handle:
      handle: {mass: 0.1, radius: 0.01, length: 0.1}
      shaft: {mass: 0.1, radius: 0.01, length: 0.06}
    omega: [5, 0.01, 0.01]
animation_width: 10000
