# expect: 3:1: expected a key of a flip_timing experiment, got unknown key 'plateau_levle' (did you mean 'plateau_level'?)
kind: flip_timing
plateau_levle: 0.8
rk4_steps: 4096
