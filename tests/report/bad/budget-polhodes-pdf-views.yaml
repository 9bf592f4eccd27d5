# expect: 5:1: expected at most 1.07e+09 bytes held at once per experiment
# 1200 pixels a side in the PNG, but the PDF draws the view at 200 dpi: 8000 a side.
kind: polhodes
size: [40, 40]
dpi: 30
