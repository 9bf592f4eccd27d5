# expect: 2:1: expected key 'cases' (a list of 1 to 48 cases), got a mapping without it
kind: validation
periods: 2
