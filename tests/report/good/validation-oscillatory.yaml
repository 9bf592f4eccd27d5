# The oscillatory validation figure (the layout of the paper notebook's validation figure):
# four bound archetypes at three energies each, one period per panel.
kind: validation
title: Spectral series against RK4
author: quartic-report tests
size: [10, 6]
cases:
  - {sigma: 1, gamma: 1, epsilon: 0.1}
  - {sigma: 1, gamma: 1, epsilon: 0.5}
  - {sigma: 1, gamma: 1, epsilon: 1}
  - {sigma: 1, gamma: -1, epsilon: -0.25, label: trapped}
  - {sigma: 1, gamma: -1, epsilon: -0.001}
  - {sigma: 1, gamma: -1, epsilon: 0.001}
  - {sigma: 1, gamma: 0, epsilon: 0.1}
  - {sigma: 1, gamma: 0, epsilon: 0.5}
  - {sigma: 1, gamma: 0, epsilon: 1}
  - {sigma: -1, gamma: 1, epsilon: 0.25}
  - {sigma: -1, gamma: 1, epsilon: 0.49}
  - {sigma: -1, gamma: 1, epsilon: 0.499}
