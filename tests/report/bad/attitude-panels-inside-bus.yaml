# expect: 4:5: expected 'spacecraft' of body 1 to be a shape the core can build, got quartic::core::spacecraft_body: the panel offset 1 puts the panels inside the bus: it must be at least (bus edge + panel length)/2 = 2.75
kind: attitude
bodies:
  - spacecraft:
      bus: {mass: 500, size: [1.2, 1.5, 1.8]}
      panels: {mass: 20, width: 1, length: 4, thickness: 0.03, offset: 1}
    omega: [0.5, 0.03, 0.05]
