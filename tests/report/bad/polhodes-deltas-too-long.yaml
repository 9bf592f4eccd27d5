# expect: 3:9: expected 'deltas' to be a list of 1 to 24 distances δ = 2 I2 E/L² − 1, each in (-0.375, 0.666667) (E between L²/(2 I1) and L²/(2 I3)) and not 0, got a list of 25 items
kind: polhodes
deltas: [-0.3, -0.28, -0.26, -0.24, -0.22, -0.2, -0.18, -0.16, -0.14, -0.12, -0.1, -0.08, -0.06, -0.04, -0.02, 0.02, 0.04, 0.06, 0.08, 0.1, 0.12, 0.14, 0.16, 0.18, 0.25]
