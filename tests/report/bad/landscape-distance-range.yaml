# expect: 3:24: expected the max in 'distance_range' to be a number at least 1e-12 and below 0.5, got 0.7
kind: spectral_landscape
distance_range: [1e-6, 0.7]
