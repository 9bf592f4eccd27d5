# expect: 4:3: expected 'bodies' to be a list of 1 to 3 bodies, got a list of 4 items
kind: attitude
bodies:
  - {moments: [3, 2, 1.5], omega: [1, 0.1, 0.1]}
  - {moments: [3, 2, 1.5], omega: [1, 0.1, 0.1]}
  - {moments: [3, 2, 1.5], omega: [1, 0.1, 0.1]}
  - {moments: [3, 2, 1.5], omega: [1, 0.1, 0.1]}
