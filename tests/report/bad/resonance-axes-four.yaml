# expect: 5:26: expected 'axes' of drive 1 to be a list of 1 body axes 1, 2 or 3 (the rate ω_a read), got 4
kind: resonance
body: {C1: 1, T: 16}
drives:
  - {drive: rate, axes: [4]}
