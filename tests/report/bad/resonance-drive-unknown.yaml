# expect: 5:13: expected 'drive' of drive 1 to be one of rate, acceleration, centrifugal, got 'torque'
kind: resonance
body: {C1: 1, T: 16}
drives:
  - {drive: torque, axes: [1]}
