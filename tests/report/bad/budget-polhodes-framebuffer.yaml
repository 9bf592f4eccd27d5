# expect: 6:1: expected at most 1.07e+09 bytes held at once per experiment
# A view of about 15000 pixels a side: "incomplete framebuffer" after 2.8 GB, exit 1.
kind: polhodes
title: Too large a view
size: [27, 27]
dpi: 600
