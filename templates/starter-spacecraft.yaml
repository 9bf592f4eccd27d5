# Starter experiment: torque-free spacecraft rotation (the paper's Fig. 2). One column per
# body: the angular velocity against time (spectral lines, RK4 dots) and its spectrum
# (the parity-selected lines of the shared clock, with RK4's Fourier coefficients).
# Copy this file, edit it, and run:  quartic-report run my-spacecraft.yaml
# The full reference is templates/SCHEMA.md.

kind: spacecraft

title: Torque-free rotation about the principal axes
caption: ""
author: ""
size: [10, 4]            # inches
dpi: 150
tolerance: 1e-9          # largest |analytic - RK4| coefficient, relative to the largest

# One to six columns, each in one of two forms:
#   {C1, T}               the paper's normalized form: y(0) = (sqrt C1, 0, sqrt C3) with C3 < C1
#                         chosen so that the period is T (T > 2 pi / sqrt C1); optional
#                         moments: [I1, I2, I3], decreasing, default [8, 5, 3]
#   {moments, omega}      any body [I1, I2, I3] and any omega(0) = [w1, w2, w3] with a
#                         finite period (not the separatrix E = L^2 / (2 I2))
# `label` is optional.
columns:
  - {C1: 1, T: 8, label: "T = 8"}
  - {C1: 1, T: 16, label: "T = 16"}
  - {moments: [3, 2, 1], omega: [1.0, 0.5, -0.7], label: any body}

rows: [time, spectrum]   # either or both
envelopes: true          # the continuum kernels 1/cosh, 1/sinh through the lines
numerical_spectrum: true # RK4's Fourier coefficients over the lines
frequency_range: [0, 4]  # the spectrum panels' frequency axis
weight_range: [1e-3, 10] # the spectrum panels' logarithmic weight axis
periods: 1               # time panels: periods drawn
samples: 400             # time panels: points of the RK4 lines
markers: 33              # time panels: spectral-series dots
fourier_samples: 512     # RK4 samples per period for the Fourier projection
rk4_steps: 32768         # RK4 steps per period
relative_tolerance: 1e-6 # relative agreement of every harmonic above 1e-6 of the largest
