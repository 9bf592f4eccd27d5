# expect: 3:7: expected the body to be a periodic motion, got the Dzhanibekov separatrix
kind: resonance
body: {moments: [3, 2, 1.5], omega: [0.1, 1, 0.2]}
drives:
  - {drive: rate, axes: [1]}
