# expect: 2:7: got unknown kind 'validaton' (did you mean 'validation'?)
kind: validaton
cases:
  - {sigma: 1, gamma: 1, epsilon: 0.5}
