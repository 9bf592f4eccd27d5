# The harmonic map of sec:spacecraft ("Parity selection gives engineering leverage"): a
# point mass of 0.2 moved along the minor axis of the body (3, 2, 1) from the centre to
# a distance 3, the body-frame angular momentum (1, 0, 0.5) held. The rotation starts
# about the major axis (C1 > C3: DC on axis 1) and crosses the Dzhanibekov separatrix
# near d = 1.086, where the DC branch moves to axis 3; on the way the allowed lines
# n Ω0 sweep through the two structural modes.
kind: harmonic_map
title: Harmonic map of a mass moved along the minor axis
author: quartic-report
caption: >-
  Allowed lines n Ω0 of each body axis (one panel each) in their parity channels (odd
  sine, odd cosine, even cosine + DC), shaded by spectral weight and hidden below 1e-3 of
  the largest, against the distance of a moving mass; dotted horizontal lines: structural
  modes; circles: resonant crossings; vertical dashed line: the separatrix, where every
  line falls to zero frequency and the DC branch moves from axis 1 to axis 3.
size: [10, 5]
dpi: 150
family:
  sweep: moving_mass
  moments: [3, 2, 1]
  axis: 3
  mass: 0.2
  range: [0, 3]
  momentum: [1, 0, 0.5]
samples: 301
max_harmonic: 9
threshold: 1e-3
modes:
  - {name: panel bending, frequency: 0.5}
  - {name: boom torsion, frequency: 1.3, axes: [1, 3]}
frequency_range: [0, 2]
