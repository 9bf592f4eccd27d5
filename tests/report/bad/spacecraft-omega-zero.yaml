# expect: 4:33: expected 'omega' of column 1 to be a nonzero angular velocity, got [0, 0, 0] (a body at rest)
kind: spacecraft
columns:
  - {moments: [3, 2, 1], omega: [0, 0, 0]}
