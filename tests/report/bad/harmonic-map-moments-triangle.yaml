# expect: 5:12: expected 'moments' of the family to be moments a body can have (each at most the sum of the other two), got [10, 2, 1]: I1 = 10 > I2 + I3 = 3
kind: harmonic_map
family:
  sweep: rods
  moments: [10, 2, 1]
  axis: 3
  mass: 0.1
  range: [0, 3]
  omega: [0.3, 0, 1]
