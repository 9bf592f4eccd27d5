# expect: 8:9: expected 'frames' to be an integer from 2 to 16, got 2.5
kind: attitude
bodies:
  - t_handle:
      handle: {mass: 0.1, radius: 0.01, length: 0.1}
      shaft: {mass: 0.1, radius: 0.01, length: 0.06}
    omega: [5, 0.01, 0.01]
frames: 2.5
