# expect: 4:10: expected δ 1 of 'deltas' to be off the separatrix, got quartic::core::polhode: needs a body with a finite period
kind: polhodes
moments: [3, 2, 1.5]
deltas: [-5.551115123125783e-17]
