# expect: 4:28: expected a key of an attitude body, got unknown key 'omgea' (did you mean 'omega'?)
kind: attitude
bodies:
  - {moments: [3, 2, 1.5], omgea: [1, 0.1, 0.1]}
