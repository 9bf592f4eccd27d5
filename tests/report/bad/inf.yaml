# expect: 3:11: expected the min in 'q_range' to be a finite number, got -.inf
kind: archetypes
q_range: [-.inf, 1]
