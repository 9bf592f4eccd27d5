# expect: 4:1: expected at most 1.07e+09 bytes held at once per experiment
kind: spectral_landscape
size: [20, 20]
dpi: 600
