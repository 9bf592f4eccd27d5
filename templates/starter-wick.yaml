# Starter experiment: the Wick rotation tau -> i tau of the harmonic archetype
# (0,+1) into (0,-1) (Discussion): cos -> cosh (bounce), sin -> sinh (transit), and
# the separatrix e^(Omega0 tau)/2 between them.
# Copy this file, edit it, and run:  quartic-report run my-wick.yaml
# The full reference is templates/SCHEMA.md.

kind: wick

title: "Wick rotation: clock, parity and continuum"
size: [10, 5]            # inches
dpi: 150

t_range: [-4, 4]         # time axis
y_range: [-4, 4]         # displacement axis
energy: 1                # real-time amplitude^2 eps > 0; the bounce uses -eps, the transit +eps
samples: 400
markers: 33
