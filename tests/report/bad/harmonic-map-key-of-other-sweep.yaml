# expect: 9:3: expected a key of a moving_mass family, got unknown key 'hub_radius' (known keys: sweep, moments, range, omega, momentum, axis, mass)
kind: harmonic_map
family:
  sweep: moving_mass
  moments: [3, 2, 1]
  axis: 3
  mass: 0.2
  range: [0, 3]
  hub_radius: 0.5
  momentum: [1, 0, 0.5]
