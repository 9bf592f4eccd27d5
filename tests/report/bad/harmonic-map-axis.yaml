# expect: 6:9: expected 'axis' of the family to be an integer from 1 to 3, got 4
kind: harmonic_map
family:
  sweep: rods
  moments: [3, 2, 1]
  axis: 4
  mass: 0.1
  range: [0, 3]
  omega: [0.3, 0, 1]
