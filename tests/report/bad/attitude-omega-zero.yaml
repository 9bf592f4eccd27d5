# expect: 4:35: expected 'omega' of body 1 to be a nonzero angular velocity, got [0, 0, 0] (a body at rest)
kind: attitude
bodies:
  - {moments: [3, 2, 1.5], omega: [0, 0, 0]}
