kind: harmonic_map
samples: 3
