# expect: 6:6: expected 'rk4' to be a list of 0 to 16 values of ω_s/Ω0 within 'range' [0.2, 8], got 4.5
kind: resonance
body: {C1: 1, T: 16}
drives:
  - {drive: rate, axes: [1]}
rk4: 4.5
