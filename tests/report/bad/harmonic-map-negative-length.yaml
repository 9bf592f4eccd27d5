# expect: 9:10: expected 'range' of the family (the appendage lengths) to be lengths at least 0, got [-1, 2]
kind: harmonic_map
family:
  sweep: tip_masses
  moments: [3, 2, 1]
  axis: 1
  mass: 0.1
  hub_radius: 0.5
  range: [-1, 2]
  omega: [0.3, 0, 1]
