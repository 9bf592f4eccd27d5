# expect: 7:6: expected 'rk4' to be a list of 0 to 16 values of ω_s/Ω0 within 'range' [0.2, 8]
kind: resonance
body: {C1: 1, T: 16}
drives:
  - {drive: rate, axes: [1]}
range: [0.2, 8]
rk4: [0.1]
