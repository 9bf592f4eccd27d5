# expect: 8:18: expected a format of 'animation' to be gif or mp4, got 'avi'
kind: attitude
bodies:
  - t_handle:
      handle: {mass: 0.1, radius: 0.01, length: 0.1}
      shaft: {mass: 0.1, radius: 0.01, length: 0.06}
    omega: [5, 0.01, 0.01]
animation: [gif, avi]
