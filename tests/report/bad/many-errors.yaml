# expect: 6:6: expected 'dpi' to be an integer from 30 to 600, got 20
# expect: 7:10: expected 'samples' to be an integer from 2 to 100000, got -5
# expect: 8:1: got unknown key 'smaples' (did you mean 'samples'?)
# expect: 9:12: expected the height_in in 'size' to be a number from 1 to 40, got 0
kind: archetypes
dpi: 20
samples: -5
smaples: 10
size: [10, 0]
