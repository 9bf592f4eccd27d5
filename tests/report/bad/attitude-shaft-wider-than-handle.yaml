# expect: 4:5: expected 't_handle' of body 1 to be a shape the core can build, got quartic::core::t_handle: the shaft diameter 0.40000000000000002 must not exceed the handle length 0.10000000000000001
kind: attitude
bodies:
  - t_handle:
      handle: {mass: 0.1, radius: 0.01, length: 0.1}
      shaft: {mass: 0.1, radius: 0.2, length: 0.06}
    omega: [5, 0.01, 0.01]
