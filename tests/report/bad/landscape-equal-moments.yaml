# expect: 4:10: expected 'moments' to be decreasing [I1 > I2 > I3]
kind: spectral_landscape
axis: 1
moments: [5, 3, 3]
