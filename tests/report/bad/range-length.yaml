# expect: 3:10: expected 'q_range' to be a list of 2 numbers [min, max], got a list of 3 items
kind: archetypes
q_range: [1, 2, 3]
