# expect: 4:16: expected 'T' of column 1 to be above 2π/√C1 = 6.28319 (the shortest clock of the normalized form, C3 -> 0), got 6
kind: spacecraft
columns:
  - {C1: 1, T: 6}
  - {C1: 1, T: 16}
