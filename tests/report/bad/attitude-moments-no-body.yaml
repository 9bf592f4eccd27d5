# expect: 4:15: expected 'moments' of body 1 to be moments a body can have (each at most the sum of the other two), got [5, 1, 1]: I1 = 5 > I2 + I3 = 2
kind: attitude
bodies:
  - {moments: [5, 1, 1], omega: [1, 0.1, 0.1]}
