# Starter experiment: the nine archetypes of the quartic backbone
#   V(q) = sigma q^4/2 + gamma q^2,  sigma, gamma in {-1, 0, +1}   (eq:quartic_backbone)
# one panel each, the bound regions shaded, the dashed energy range of oscillation.
# Copy this file, edit it, and run:  quartic-report run my-archetypes.yaml
# Every key but `kind` is optional; the values below are the defaults.
# The full reference is templates/SCHEMA.md.

kind: archetypes

# Figure settings (common to every kind).
title: ""                # drawn above the panels; empty: no title
caption: ""              # drawn below the figure; empty: none
author: ""               # PDF metadata
size: [10, 6]            # [width, height] in inches, each 1 to 40
dpi: 150                 # PNG resolution, 30 to 600
# style: my-style.yaml   # a style sheet, relative to this file
tolerance: 1e-9          # pass/fail threshold of numerical checks

# What to draw.
q_range: [-1.5, 1.5]     # horizontal range of q in every panel
v_range: [-1, 1]         # vertical range of V(q)
samples: 400             # points along each curve, 2 to 100000
