# expect: 4:8: a [ list that is not closed with ']'
kind: archetypes
q_range: [-1, 1
samples: 10
