# expect: 6:5: expected each drive and its axes once (a panel each), got drive 2 repeating drive 1
kind: resonance
body: {C1: 1, T: 16}
drives:
  - {drive: centrifugal, axes: [2, 3]}
  - {drive: centrifugal, axes: [3, 2]}
