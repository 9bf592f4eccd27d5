# expect: 3:6: expected 'dpi' to be an integer from 30 to 600, got the string 'high'
kind: archetypes
dpi: high
