kind: flip_timing
