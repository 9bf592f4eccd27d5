# expect: 2:1: expected key 'family' (a mapping with 'sweep'), got a mapping without it
kind: harmonic_map
samples: 101
modes: []
