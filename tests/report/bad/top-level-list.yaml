# expect: 2:1: expected a mapping with 'kind', got a list of 2 items
- kind: archetypes
- kind: wick
