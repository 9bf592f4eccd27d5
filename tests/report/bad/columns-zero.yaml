# expect: 5:10: expected 'columns' to be an integer from 1 to 8, got 0
kind: validation
cases:
  - {sigma: 0, gamma: 1, epsilon: 1}
columns: 0
