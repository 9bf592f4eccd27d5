# expect: 4:3: expected 'cases' to be a list of 1 to 48 cases, got a mapping
kind: validation
cases:
  sigma: 1
  gamma: 1
  epsilon: 0.5
