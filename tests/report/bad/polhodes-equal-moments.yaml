# expect: 3:10: expected 'moments' to be decreasing [I1 > I2 > I3] (the principal order of the normalized form), got [5, 5, 3]
kind: polhodes
moments: [5, 5, 3]
