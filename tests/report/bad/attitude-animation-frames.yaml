# expect: 9:19: expected 'animation_frames' to be an integer from 2 to 2000, got 1
kind: attitude
bodies:
  - t_handle:
      handle: {mass: 0.1, radius: 0.01, length: 0.1}
      shaft: {mass: 0.1, radius: 0.01, length: 0.06}
    omega: [5, 0.01, 0.01]
animation: [gif]
animation_frames: 1
