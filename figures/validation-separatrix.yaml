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
# RK4 step: at 2.5e-4 RK4 sits on its round-off floor here (2.7e-12 and 1.3e-13 of the
# amplitude over τ ≤ 8, measured); the core's near-separatrix default, 7e-6 to 1e-5, gives
# the same numbers with 30 times the steps.
dt: 2.5e-4
cases:
  - {sigma: 1, gamma: -1}
  - {sigma: -1, gamma: 1}
