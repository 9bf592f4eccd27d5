# expect: 3:9: expected 'deltas' to be a list of 1 to 24 distances δ = 2 I2 E/L² − 1, each in (-0.375, 0.666667) (E between L²/(2 I1) and L²/(2 I3)) and not 0, got an empty list
kind: polhodes
deltas: []
