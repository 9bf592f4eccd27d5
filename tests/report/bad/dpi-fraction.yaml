# expect: 3:6: expected 'dpi' to be an integer from 30 to 600, got 150.5
kind: archetypes
dpi: 150.5
