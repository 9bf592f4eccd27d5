# expect: 3:6: expected 'dpi' to be an integer from 30 to 600, got 1200
kind: archetypes
dpi: 1200
