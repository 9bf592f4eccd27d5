# expect: 4:15: expected the b in 'box' of body 1 to be a positive number, got -2
kind: attitude
bodies:
  - {box: [1, -2, 1], mass: 1, omega: [1, 0.1, 0.1]}
