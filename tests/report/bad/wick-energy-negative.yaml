# expect: 3:9: expected 'energy' to be a number above 0 and at most 1000000, got -1
kind: wick
energy: -1
