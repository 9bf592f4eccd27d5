# expect: 9:19: expected 'animation_height' to be even for mp4 (H.264 in yuv420p halves the chroma planes), got 541
kind: attitude
bodies:
  - t_handle:
      handle: {mass: 0.1, radius: 0.01, length: 0.1}
      shaft: {mass: 0.1, radius: 0.01, length: 0.06}
    omega: [5, 0.01, 0.01]
animation: [mp4]
animation_height: 541
