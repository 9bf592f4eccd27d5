# Starter experiment: spectral series against RK4, one panel per case, over whole
# periods (the paper's validation figure). Every case must be a bound periodic motion.
# Copy this file, edit it, and run:  quartic-report run my-validation.yaml
# The full reference is templates/SCHEMA.md.

kind: validation

title: Spectral series against RK4
caption: ""
author: ""
size: [10, 6]            # inches
dpi: 150
tolerance: 1e-9          # largest |series - RK4| that passes

# One to 48 cases, each in exactly one of four forms:
#   {sigma, gamma, epsilon}   backbone signs and scaled energy (eq:quartic_backbone)
#   {c4, c2, energy}          physical U = c4 x^4 + c2 x^2 and energy E (eq:quartic_physical)
#   {sigma, gamma, x0, v0}    backbone signs, any initial state
#   {c4, c2, x0, v0}          physical coefficients, any initial state
# With an energy, the motion starts at the paper's canonical initial condition.
# `label` is optional. Bound energies: (+1,+1) and (+1,0) eps > 0; (+1,-1) eps > -1/2
# but not 0 (the separatrix); (-1,+1) 0 < eps < 1/2; (0,+1) eps > 0.
cases:
  - {sigma: 1, gamma: 1, epsilon: 0.5}
  - {sigma: 1, gamma: -1, epsilon: -0.25, label: trapped in one well}
  - {sigma: 1, gamma: -1, epsilon: 0.001, label: crossing the barrier}
  - {sigma: 1, gamma: 0, epsilon: 0.5}
  - {sigma: -1, gamma: 1, epsilon: 0.49}
  - {c4: 0.25, c2: -1, x0: 1.5, v0: 0.2, label: physical units from a state}

periods: 1               # periods drawn per panel
samples: 400             # line points per panel
markers: 33              # RK4 dots per panel (0: none)
# dt: 1e-3               # RK4 step, 1e-6 to 0.1; default: the core's choice
columns: 3               # panels per row, 1 to 8
