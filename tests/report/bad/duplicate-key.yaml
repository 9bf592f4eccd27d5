# expect: 5:1: expected each key once, got 'dpi' again (first given at line 3)
kind: archetypes
dpi: 150
samples: 200
dpi: 300
