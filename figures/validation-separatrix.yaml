# The two separatrices as the continuum limit (eq:spectral_sep): the Fourier
# integral against the closed form and RK4.
kind: separatrix
title: "Validation: separatrices"
author: quartic-report
caption: >-
  The separatrices of (+1, −1) at ε = 0 and (−1, +1) at ε = 1/2: the continuum
  integral of eq. (spectral_sep) (line) against the closed forms √2 sech(√2 τ) and
  tanh τ and against RK4 (dots).
size: [6, 4]
dpi: 150
t_end: 8
cases:
  - {sigma: 1, gamma: -1}
  - {sigma: -1, gamma: 1}
