# expect: 4:27: expected a key of a separatrix case, got unknown key 'epsilon' (known keys: label, sigma, gamma, c4, c2)
kind: separatrix
cases:
  - {sigma: 1, gamma: -1, epsilon: 0}
