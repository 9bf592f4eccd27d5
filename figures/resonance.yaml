# Resonance avoidance (sec:spacecraft, "Parity selection gives engineering leverage", A):
# a structural mode of frequency omega_s and damping ratio zeta = 0.01 driven by the
# Fig. 2 body of period T = 16 (C1 = 1, moments (8, 5, 3)). Upper row: driven by the
# rate of each axis, the paper's statement; middle row: by its Euler-force load
# d omega_a / dt; lower row: by the centrifugal load omega_3^2, a product of two
# odd-channel components, which holds even harmonics and a DC term. Each panel: the
# exact steady-state RMS against omega_s / Omega0 from 0.2 to 8, RK4 dots from Euler's
# equations with the mode integrated from rest, marks at every n Omega0 (solid where the
# load holds the harmonic, faint where it is absent) and eta(t) at the strongest
# resonance, exact against RK4, in an inset.
kind: resonance
title: Structural resonance driven by the tumbling body
author: quartic-report
caption: >-
  Steady-state RMS response of a structural mode (ζ = 0.01) against its frequency
  ω_s/Ω0, for the Fig. 2 body at T = 16. A mode couples to the tumbling only where
  ω_s ≈ nΩ0 and the load holds the harmonic n: the rates and their Euler-force loads keep
  their axis's parity channel, so the faint marks (absent harmonics) show no peak, while
  the centrifugal load ω3², a product of two odd-channel components, holds the even
  harmonics and a DC term. Lines: exact, from the Fourier series; dots: RK4 of Euler's
  equations with the mode, from rest until the transient has decayed; insets: η(t) over
  the last period at the strongest resonance, exact (line) against RK4 (dots).
size: [12, 9]
dpi: 150
tolerance: 1e-6
layout_accept:
  - {rule: on_data, text: inset, reason: "the marks at n Omega0 run on behind the insets; the curves pass below them"}
body: {C1: 1, T: 16}
zeta: 0.01
range: [0.2, 8]
samples: 801
rk4: [4.5]
drives:
  - {drive: rate, axes: [1]}
  - {drive: rate, axes: [2]}
  - {drive: rate, axes: [3]}
  - {drive: acceleration, axes: [1]}
  - {drive: acceleration, axes: [2]}
  - {drive: acceleration, axes: [3]}
  - {drive: centrifugal, axes: [3, 3]}
