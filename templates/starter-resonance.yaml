# Starter experiment: structural resonance driven by a tumbling body. A structural mode
# eta'' + 2 zeta omega_s eta' + omega_s^2 eta = g(t) is driven by the body through its
# rate omega_a, its Euler-force load d omega_a/dt or the centrifugal load omega_a omega_b;
# the steady-state RMS of eta is drawn against omega_s / Omega0, exact from the Fourier
# series with RK4 dots, the harmonics n Omega0 marked solid where the load holds them and
# faint where they are absent, and eta(t) at the strongest resonance in an inset.
# Copy this file, edit it, and run:  quartic-report run my-resonance.yaml
# The full reference is templates/SCHEMA.md.

kind: resonance

title: Structural resonance of a tumbling body
size: [12, 9]
dpi: 150
tolerance: 1e-6           # RK4 against the exact RMS, relative

body: {C1: 1, T: 16}      # the paper's normalized form, or {moments: [...], omega: [...]}
zeta: 0.01                # the damping ratio of every drive that gives none
range: [0.2, 8]           # the sweep of omega_s / Omega0
samples: 801              # sweep points, besides 13 about each n Omega0
rk4: []                   # omega_s / Omega0 of further RK4 dots (the strongest peak has one)
series_tolerance: 1e-16   # truncation of the series and of their products
drives:                   # rate, acceleration: axes [a]; centrifugal: axes [a, b]
  - {drive: rate, axes: [1]}
  - {drive: rate, axes: [2]}
  - {drive: rate, axes: [3]}
  - {drive: centrifugal, axes: [3, 3], zeta: 0.02}
