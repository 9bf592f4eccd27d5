# expect: 5:14: expected a row of 'rows' to be time or spectrum, got 'spectrun' (did you mean 'spectrum'?)
kind: spacecraft
columns:
  - {C1: 1, T: 8}
rows: [time, spectrun]
