# expect: 4:15: expected the b in 'box' of body 1 to be a finite number, got .nan
kind: attitude
bodies:
  - {box: [1, .nan, 3], mass: 1, omega: [1, 0.1, 0.1]}
