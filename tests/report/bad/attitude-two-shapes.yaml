# expect: 4:5: expected exactly one of moments, box, t_handle, spacecraft in body 1, got moments, box
kind: attitude
bodies:
  - {moments: [3, 2, 1], box: [1, 2, 3], mass: 1, omega: [1, 0.1, 0.1]}
