# expect: 3:1: expected key 'cases' (a list of 1 to 48 cases), got a mapping without it
# expect: 4:1: got unknown key 'caes' (did you mean 'cases'?)
kind: validation
caes:
  - {sigma: 1, gamma: 1, epsilon: 0.5}
