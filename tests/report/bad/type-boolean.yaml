# expect: 3:10: expected 'samples' to be an integer from 2 to 100000, got the boolean true
kind: archetypes
samples: true
