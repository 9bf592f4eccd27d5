# expect: 8:14: expected 'arrangement' to be one of rows, columns, got 'colums' (did you mean 'columns'?)
kind: attitude
bodies:
  - t_handle:
      handle: {mass: 0.1, radius: 0.01, length: 0.1}
      shaft: {mass: 0.1, radius: 0.01, length: 0.06}
    omega: [5, 0.01, 0.01]
arrangement: colums
