# expect: 3:10: expected 'samples' to be an integer from 2 to 100000, got 1
kind: wick
samples: 1
