# expect: 4:5: expected key 'gamma' (-1, 0 or 1) in case 1, got a mapping without it
kind: validation
cases:
  - {sigma: 1, epsilon: 0.5}
