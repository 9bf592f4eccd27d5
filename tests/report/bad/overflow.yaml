# expect: 6:13: expected 'energy' of case 1 to be a finite number, got 1e999
kind: validation
cases:
  - c4: 1
    c2: 1
    energy: 1e999
