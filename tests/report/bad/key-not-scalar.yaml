# expect: 3:1: expected a key (a name), got a list of 2 items
kind: archetypes
[a, b]: 1
