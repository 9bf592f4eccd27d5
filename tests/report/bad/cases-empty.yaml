# expect: 3:8: expected 'cases' to be a list of 1 to 8 cases, got an empty list
kind: separatrix
cases: []
