# expect: 4:35: expected 'epsilon' of case 1 to be a finite number, got .nan
kind: validation
cases:
  - {sigma: 1, gamma: 1, epsilon: .nan}
