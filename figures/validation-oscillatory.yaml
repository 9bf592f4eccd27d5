# Spectral series (eq:spectral_osc) against RK4 for the four bound, nontrivial
# archetypes at three energies each, one period per panel.
kind: validation
title: "Validation: oscillatory regimes"
author: quartic-report
caption: >-
  Spectral solutions (lines) against RK4 references (dots) over one period T for the four
  bound archetypes. The area to zero is shaded so that the DC offset of the trapped
  (+1, −1) branch at ε < 0 shows.
size: [10, 6]
dpi: 150
tolerance: 1e-9
columns: 3
periods: 1
cases:
  - {sigma: 1, gamma: 1, epsilon: 0.1}
  - {sigma: 1, gamma: 1, epsilon: 0.5}
  - {sigma: 1, gamma: 1, epsilon: 1.0}
  - {sigma: 1, gamma: -1, epsilon: -0.25}
  - {sigma: 1, gamma: -1, epsilon: -0.001}
  - {sigma: 1, gamma: -1, epsilon: 0.001}
  - {sigma: 1, gamma: 0, epsilon: 0.1}
  - {sigma: 1, gamma: 0, epsilon: 0.5}
  - {sigma: 1, gamma: 0, epsilon: 1.0}
  - {sigma: -1, gamma: 1, epsilon: 0.25}
  - {sigma: -1, gamma: 1, epsilon: 0.49}
  - {sigma: -1, gamma: 1, epsilon: 0.499}
