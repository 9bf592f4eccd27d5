# expect: 6:10: expected 'range' of the family (the energy ratios 2 E I2 / L²) to lie strictly between I2/I1 = 0.666667 and I2/I3 = 2 (rotation about the major and about the minor axis), got [0.5, 1.2]
kind: harmonic_map
family:
  sweep: energy_ratio
  moments: [3, 2, 1]
  range: [0.5, 1.2]
