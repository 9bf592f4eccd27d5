# expect: 2:1: expected key 'rows'
kind: wick_pairs
samples: 100
