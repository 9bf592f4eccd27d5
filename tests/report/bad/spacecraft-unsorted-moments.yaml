# expect: 4:28: expected 'moments' of column 1 to be decreasing [I1 > I2 > I3] (the principal order of the normalized form), got [3, 5, 8]
kind: spacecraft
columns:
  - {C1: 1, T: 8, moments: [3, 5, 8]}
