# expect: 5:5: expected either C1, T (the paper's normalized form) or moments, omega in column 1, got both
# expect: 6:5: expected either C1, T (the paper's normalized form) or moments, omega in column 2, got neither
kind: spacecraft
columns:
  - {C1: 1, T: 8, omega: [1, 0, 1]}
  - {moments: [3, 2, 1]}
