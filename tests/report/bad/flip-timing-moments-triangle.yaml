# expect: 3:10: expected 'moments' to be moments a body can have (each at most the sum of the other two), got [10, 2, 1]: I1 = 10 > I2 + I3 = 3
kind: flip_timing
moments: [10, 2, 1]
