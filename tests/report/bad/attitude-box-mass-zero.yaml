# expect: 4:28: expected 'mass' of body 1 to be a positive number, got 0
kind: attitude
bodies:
  - {box: [1, 2, 3], mass: 0, omega: [1, 0.1, 0.1]}
