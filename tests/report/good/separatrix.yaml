# Both separatrices, one of them also in physical units.
kind: separatrix
t_end: 12
cases:
  - {sigma: 1, gamma: -1, label: "(+1,-1) at epsilon = 0"}
  - {sigma: -1, gamma: 1}
  - {c4: -2, c2: 0.5}
