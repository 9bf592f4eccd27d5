# expect: 5:32: expected 'axes' of drive 1 to be a list of 2 body axes 1, 2 or 3
kind: resonance
body: {C1: 1, T: 16}
drives:
  - {drive: centrifugal, axes: [3]}
