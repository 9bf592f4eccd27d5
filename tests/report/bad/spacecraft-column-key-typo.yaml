# expect: 5:5: expected a key of a spacecraft column, got unknown key 'omgea' (did you mean 'omega'?)
kind: spacecraft
columns:
  - moments: [3, 2, 1]
    omgea: [1, 0.5, -0.7]
