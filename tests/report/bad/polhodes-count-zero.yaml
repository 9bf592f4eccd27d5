# expect: 3:8: expected 'count' to be an integer from 1 to 24, got 0
kind: polhodes
count: 0
