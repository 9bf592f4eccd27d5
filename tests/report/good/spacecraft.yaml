# A spacecraft experiment with both column forms and non-default keys.
kind: spacecraft
title: Two bodies
columns:
  - {C1: 2.25, T: 6, moments: [4, 3, 2], label: normalized}
  - moments: [3.0, 5.0, 2.5]
    omega: [0.3, -1.2, 0.8]
rows: [spectrum]
envelopes: false
numerical_spectrum: true
frequency_range: [0, 6]
weight_range: [1e-4, 5]
periods: 2
samples: 300
markers: 0
fourier_samples: 256
rk4_steps: 8192
relative_tolerance: 1e-5
