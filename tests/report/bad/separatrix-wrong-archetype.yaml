# expect: 5:5: expected an archetype with a separatrix, (+1,-1) or (-1,+1), in case 2, got (+1,+1)
kind: separatrix
cases:
  - {sigma: 1, gamma: -1}
  - {sigma: 1, gamma: 1}
