# Starter experiment: the harmonic map (Campbell diagram) of a spacecraft family. One
# design parameter is swept; each axis's allowed lines n Omega0 are drawn in their parity
# channel (odd sine, odd cosine, even cosine + DC) against it, with the structural mode
# frequencies, the crossings where a line of enough weight meets a mode, and the
# separatrix where the DC branch moves from one stable axis to the other.
# Copy this file, edit it, and run:  quartic-report run my-map.yaml
# The full reference is templates/SCHEMA.md.

kind: harmonic_map

title: Harmonic map of a moving mass
size: [8, 5]
dpi: 150

family:
  sweep: moving_mass      # moving_mass, rods, tip_masses or energy_ratio
  moments: [3, 2, 1]      # the base body
  axis: 3                 # the body axis the mass moves along
  mass: 0.2
  range: [0, 3]           # the distance of the mass from the centre
  momentum: [1, 0, 0.5]   # body-frame angular momentum I omega held fixed (or omega: [...])
  # rods / tip_masses: a symmetric pair along `axis`, from hub_radius out to the length
  #   swept in `range` (mass: each rod or tip mass), e.g.
  #   {sweep: rods, moments: [3, 2, 1], axis: 1, mass: 0.1, hub_radius: 0.5,
  #    range: [0, 3], omega: [0.3, 0.0, 1.0]}
  # energy_ratio: one body, omega(0) in the plane of the major and minor axes with
  #   |L| = momentum (a number, default 1) and 2 E I2 / L^2 swept in `range`, which must
  #   lie strictly between I2/I1 and I2/I3 (1 is the separatrix), e.g.
  #   {sweep: energy_ratio, moments: [3, 2, 1], momentum: 1, range: [0.8, 1.2]}

samples: 201              # parameter grid points
max_harmonic: 15          # the highest n drawn
threshold: 1e-3           # crossing weight relative to the largest coefficient of the body
modes:                    # structural modes: frequency in rad per unit time, optional axes
  - {name: panel bending, frequency: 0.5}
  - {name: boom torsion, frequency: 1.3, axes: [1, 3]}
frequency_range: [0, 2]   # the frequency axis; default: from the lines drawn
