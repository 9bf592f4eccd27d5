# expect: 4:28: expected 'mass' in body 1 only with box (moments need no mass, t_handle and spacecraft give one per part), got it with moments
kind: attitude
bodies:
  - {moments: [3, 2, 1.5], mass: 1, omega: [1, 0.1, 0.1]}
