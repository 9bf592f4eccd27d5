# expect: 4:18: expected the min in 'distance_range' to be a number at least 1e-12 and below 1, got 0
# expect: 5:16: expected 'plateau_level' to be a number above 0 and below 1, got 1
kind: flip_timing
distance_range: [0, 0.5]
plateau_level: 1
