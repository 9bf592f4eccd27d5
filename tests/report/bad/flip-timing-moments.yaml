# expect: 3:10: expected 'moments' to be decreasing [I1 > I2 > I3] (the principal order of the normalized form), got [8, 8, 3]
kind: flip_timing
moments: [8, 8, 3]
