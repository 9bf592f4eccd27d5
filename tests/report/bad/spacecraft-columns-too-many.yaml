# expect: 4:3: expected 'columns' to be a list of 1 to 6 columns, got a list of 7 items
kind: spacecraft
columns:
  - {C1: 1, T: 8}
  - {C1: 1, T: 9}
  - {C1: 1, T: 10}
  - {C1: 1, T: 11}
  - {C1: 1, T: 12}
  - {C1: 1, T: 13}
  - {C1: 1, T: 14}
