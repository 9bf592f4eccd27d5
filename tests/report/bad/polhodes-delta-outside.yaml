# expect: 3:16: expected δ 2 of 'deltas' to lie in (-0.375, 0.666667) (an energy strictly between L²/(2 I1) and L²/(2 I3)) and not 0 (the separatrix, always drawn), got -0.5
kind: polhodes
deltas: [-0.1, -0.5, 0.2]
