# expect: 6:5: expected a key of a validation case, got unknown key 'epsilom' (did you mean 'epsilon'?)
kind: validation
cases:
  - sigma: 1
    gamma: -1
    epsilom: -0.25
