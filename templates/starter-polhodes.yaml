# Starter experiment: polhodes, the path of the angular momentum L in the body frame of a
# torque-free body (Landau & Lifshitz, Mechanics §37, Fig. 50). The sphere |L| = const
# cut by the energy ellipsoids L1^2/I1 + L2^2/I2 + L3^2/I3 = 2E; each curve is the body's
# own L(t) over one period from the spectral omega(t), red where it circles axis 1
# (C1 > C3), blue where it circles axis 3 (C3 > C1), the separatrix E = L^2/(2 I2)
# through +-axis 2 in black.
# Copy this file, edit it, and run:  quartic-report run my-polhodes.yaml
# The full reference is templates/SCHEMA.md.

kind: polhodes

title: Polhodes on the momentum sphere
size: [10, 4.6]          # inches
dpi: 150
tolerance: 1e-9          # largest distance of a curve from its sphere and ellipsoid

moments: [8, 5, 3]       # I1 > I2 > I3
count: 8                 # energy levels evenly spaced between L^2/(2 I1) and L^2/(2 I3)
# deltas: [-0.2, -0.05, 0.05, 0.3]   # or distances delta = 2 I2 E/L^2 - 1 (replace count)
# Bodies drawn thicker, with arrows along their direction of travel: the normalized
# form of the spacecraft figure {T, C1} or an angular velocity {omega: [w1, w2, w3]}.
bodies:
  - {T: 16, label: "T = 16"}
views:                   # one to three cameras, degrees
  - {azimuth: 35, elevation: 25}
projection: none         # or 1-2, 1-3, 2-3: a 2D panel of the curves on that plane
samples: 400             # points per curve
