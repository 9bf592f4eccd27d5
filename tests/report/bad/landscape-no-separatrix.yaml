# expect: 3:8: expected (sigma, gamma) to be an archetype with a separatrix, (+1, −1) or (−1, +1), got (+1, +1), which has none
kind: spectral_landscape
sigma: 1
gamma: 1
