# expect: 4:10: expected 'sweep' of the family to be one of moving_mass, rods, tip_masses, energy_ratio, got 'moving_mas' (did you mean 'moving_mass'?)
kind: harmonic_map
family:
  sweep: moving_mas
  moments: [3, 2, 1]
  range: [0, 3]
