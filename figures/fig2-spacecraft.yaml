# Fig. 2 of the paper: torque-free rotation about the principal axes of a spacecraft.
# Three bodies in the normalized form C1 = 1, C3 = k² (y(0) = (1, 0, k)), k chosen so
# that the shared clock eq:Dzhanibekov_period is T = 8, 16 and 32; moments (8, 5, 3),
# whose scalings y = (ω1, -ω2/2, ω3/2) are exact. Upper row: the scaled rates y1, y2, y3
# (major, intermediate, minor) over one period, RK4 lines and spectral dots. Lower row:
# the spectral weights of the parity-selected harmonics, the continuum kernels through
# them, and RK4's Fourier coefficients over one period.
kind: spacecraft
title: Rotation around the principal axes of a spacecraft
author: quartic-report
caption: >-
  Normalized angular velocities y1, y2, y3 (red, green, blue: major, intermediate, minor
  axis) for C1 = 1 and C3 = k², k chosen so that the periods are 8, 16 and 32: RK4
  (lines) against the spectral solutions (dots), the half period T/2 marked. Lower
  panels: their spectral decomposition, the weights |c_n|, |s_n| at n Ω0 (bars: axes 1
  and 3, the DC term drawn as c0 = 2 DC at frequency 0; rings: axis 2), the kernels
  ΔΩ/sinh and ΔΩ/cosh of the continuum limit through them, and RK4's Fourier
  coefficients over one period (black dots).
size: [10, 4]
dpi: 150
tolerance: 1e-9
columns:
  - {C1: 1, T: 8, label: "T = 8"}
  - {C1: 1, T: 16, label: "T = 16"}
  - {C1: 1, T: 32, label: "T = 32"}
rows: [time, spectrum]
envelopes: true
numerical_spectrum: true
frequency_range: [0, 4]
weight_range: [1e-3, 10]
periods: 1
samples: 400
markers: 33
fourier_samples: 512
rk4_steps: 32768
relative_tolerance: 1e-6
