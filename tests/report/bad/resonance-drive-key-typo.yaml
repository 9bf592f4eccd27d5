# expect: 5:30: expected a key of a drive, got unknown key 'damping' (known keys: drive, axes, zeta)
kind: resonance
body: {C1: 1, T: 16}
drives:
  - {drive: rate, axes: [1], damping: 0.01}
