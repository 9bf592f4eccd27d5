kind: archetypes
size: [1, 1]
dpi: 30
