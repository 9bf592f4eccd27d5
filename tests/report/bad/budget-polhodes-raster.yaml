# expect: 6:1: expected at most 1.07e+09 bytes held at once per experiment
# 12000 x 12000 pixels and a view of as many: 5.0 GB measured (exit 0 before the 3D
# targets were counted).
kind: polhodes
size: [20, 20]
dpi: 600
