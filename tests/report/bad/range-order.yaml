# expect: 3:10: expected 'y_range' to be increasing [min < max], got [1, -1]
kind: wick
y_range: [1, -1]
