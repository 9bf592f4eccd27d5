# A rod-pair family holding ω, and the defaults of the other keys.
kind: harmonic_map
family:
  sweep: rods
  moments: [3, 2, 1]
  axis: 1
  mass: 0.1
  hub_radius: 0.5
  range: [0, 3]
  omega: [0.3, 0.0, 1.0]
modes:
  - {frequency: 0.7, axes: [2]}
