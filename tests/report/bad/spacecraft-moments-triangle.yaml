# expect: 4:14: expected 'moments' of column 1 to be moments a body can have (each at most the sum of the other two), got [10, 2, 1]: I1 = 10 > I2 + I3 = 3
kind: spacecraft
columns:
  - moments: [10, 2, 1]
    omega: [1, 0.5, -0.7]
