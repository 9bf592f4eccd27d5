# Starter experiment: the separatrices, from the continuum integral against RK4
# (eq:spectral_sep): (+1,-1) at eps = 0 (q = sqrt2 sech(sqrt2 tau)) and (-1,+1) at
# eps = 1/2 (q = tanh tau). Only these two archetypes have a separatrix.
# Copy this file, edit it, and run:  quartic-report run my-separatrix.yaml
# The full reference is templates/SCHEMA.md.

kind: separatrix

title: The separatrices
size: [6, 4]             # inches
dpi: 150

# One to 8 cases, each {sigma, gamma} or {c4, c2} (with an optional label); the
# energy is the separatrix's own.
cases:
  - {sigma: 1, gamma: -1, label: "(+1,-1) at epsilon = 0"}
  - {sigma: -1, gamma: 1, label: "(-1,+1) at epsilon = 1/2"}

t_end: 8                 # each panel shows 0 <= t <= t_end
samples: 400
markers: 33
# dt: 1e-3
