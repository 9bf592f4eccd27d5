# expect: 5:36: expected 'zeta' of drive 1 to be a number from 0.0001 to 0.5, got 1e-5
kind: resonance
body: {C1: 1, T: 16}
drives:
  - {drive: rate, axes: [1], zeta: 1e-5}
