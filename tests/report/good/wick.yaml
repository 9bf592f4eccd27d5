# Every key of a wick experiment set away from its default.
kind: wick
title: Wick rotation
caption: |
  Real and imaginary time.
  Bounce and transit.
style: styles/plain.yaml
t_range: [-3, 5]
y_range: [-2, 2]
energy: 0.5
samples: 300
markers: 21
