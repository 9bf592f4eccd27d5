# expect: 5:34: expected 'axes' of drive 1 to be a list of 1 body axes 1, 2 or 3 (the rate ω_a read), got 1.5
kind: resonance
body: {C1: 1, T: 16}
drives:
  - {drive: acceleration, axes: [1.5]}
