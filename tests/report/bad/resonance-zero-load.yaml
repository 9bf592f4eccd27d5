# expect: 5:5: expected drive 1 to load the mode, got a load that is zero at all times (a constant rate)
kind: resonance
body: {moments: [2, 2, 1], omega: [0.3, 0.1, 1]}
drives:
  - {drive: acceleration, axes: [3]}
