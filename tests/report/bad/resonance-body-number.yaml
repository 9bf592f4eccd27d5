# expect: 3:7: expected 'body' to be a mapping {C1, T} or {moments, omega}, got 3
kind: resonance
body: 3
drives:
  - {drive: rate, axes: [1]}
