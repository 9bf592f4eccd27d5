# expect: 3:22: expected a key of a torque-free body, got unknown key 'omega0' (did you mean 'omega'?)
kind: resonance
body: {C1: 1, T: 16, omega0: [1, 0, 1]}
drives:
  - {drive: rate, axes: [1]}
