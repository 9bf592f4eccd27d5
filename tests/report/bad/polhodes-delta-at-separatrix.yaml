# expect: 4:10: expected δ 1 of 'deltas' to be off the separatrix, got quartic::core::spectral_params: the motion at E
kind: polhodes
moments: [3, 2, 1.5]
deltas: [-1e-310]
