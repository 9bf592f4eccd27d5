# expect: 5:36: expected the y in 'size' of the bus to be a positive number, got 0
kind: attitude
bodies:
  - spacecraft:
      bus: {mass: 500, size: [1.2, 0, 1.8]}
      panels: {mass: 20, width: 1, length: 4, thickness: 0.03, offset: 3}
    omega: [0.5, 0.03, 0.05]
