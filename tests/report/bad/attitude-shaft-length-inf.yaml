# expect: 6:48: expected 'length' of the shaft to be a finite number, got .inf
kind: attitude
bodies:
  - t_handle:
      handle: {mass: 0.1, radius: 0.01, length: 0.1}
      shaft: {mass: 0.1, radius: 0.01, length: .inf}
    omega: [5, 0.01, 0.01]
