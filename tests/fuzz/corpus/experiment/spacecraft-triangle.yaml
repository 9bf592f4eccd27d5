kind: spacecraft
columns:
  - {moments: [1, 2, 4], omega: [1, 1e-6, 1e-6]}
