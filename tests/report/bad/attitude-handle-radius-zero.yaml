# expect: 5:35: expected 'radius' of the handle to be a positive number, got 0
kind: attitude
bodies:
  - t_handle:
      handle: {mass: 0.1, radius: 0, length: 0.1}
      shaft: {mass: 0.1, radius: 0.01, length: 0.06}
    omega: [5, 0.01, 0.01]
