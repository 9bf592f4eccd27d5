# expect: 5:8: expected 'sides' of (−1, +1) to be [trapped]
kind: spectral_landscape
sigma: -1
gamma: 1
sides: [trapped, crossing]
