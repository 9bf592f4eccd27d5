# expect: 4:35: expected 'epsilon' of case 1 to be a finite number, got the string "0.5" (a number in quotes)
kind: validation
cases:
  - {sigma: 1, gamma: 1, epsilon: "0.5"}
