# expect: 4:3: expected either 'omega' (held fixed) or 'momentum' (the body-frame I ω, held fixed) in the family, got both
kind: harmonic_map
family:
  sweep: moving_mass
  moments: [3, 2, 1]
  axis: 3
  mass: 0.2
  range: [0, 3]
  omega: [1, 0, 0.5]
  momentum: [3, 0, 0.5]
