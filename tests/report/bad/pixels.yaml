# expect: 3:1: expected at most 16384 pixels per side, got 24000 (size 40 x 30 in at dpi 600)
kind: archetypes
size: [40, 30]
dpi: 600
