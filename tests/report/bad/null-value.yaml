# expect: 3:1: expected 'dpi' to be an integer from 30 to 600, got nothing
kind: archetypes
dpi:
samples: 100
