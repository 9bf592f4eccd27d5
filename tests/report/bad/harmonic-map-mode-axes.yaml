# expect: 11:41: expected 'axes' of mode 1 to be a list of 1 to 3 distinct body axes 1, 2, 3, got a list of 2 items
# expect: 12:29: expected 'frequency' of mode 2 to be a number above 0 and at most 1000000, got -1
kind: harmonic_map
family:
  sweep: energy_ratio
  moments: [3, 2, 1]
  momentum: 2
  range: [0.8, 1.2]
modes:
  # axes are body axes 1, 2, 3; frequencies positive
  - {name: panel, frequency: 0.5, axes: [1, 4]}
  - {name: boom, frequency: -1}
