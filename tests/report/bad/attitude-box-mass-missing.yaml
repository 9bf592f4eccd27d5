# expect: 4:5: expected key 'mass' (a positive number) in body 1, got a mapping without it
kind: attitude
bodies:
  - {box: [1, 2, 3], omega: [1, 0.1, 0.1]}
