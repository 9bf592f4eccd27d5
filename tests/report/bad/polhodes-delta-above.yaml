# expect: 4:10: expected δ 1 of 'deltas' to lie in (-0.333333, 1) (an energy strictly between L²/(2 I1) and L²/(2 I3)) and not 0 (the separatrix, always drawn), got 1.5
kind: polhodes
moments: [3, 2, 1]
deltas: [1.5]
