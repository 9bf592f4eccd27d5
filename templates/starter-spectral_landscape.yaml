# Starter experiment: the discrete-to-continuum transition at a separatrix as a 3D
# waterfall (eq:spectral_sep). One ridge per energy approaching the separatrix of a
# quartic archetype, sticks at the harmonics n Omega0 with heights log10 |c_n| or |s_n|,
# the distance to the separatrix on a log axis, and the continuum kernel
# 2 Omega0 / cosh(kappa Omega / Omega_L) (sinh in class 2) through the sticks' tops as a
# translucent surface. One panel per side of the separatrix.
# Copy this file, edit it, and run:  quartic-report run my-landscape.yaml
# The full reference is templates/SCHEMA.md.

kind: spectral_landscape

title: Spectral landscape at the separatrix
size: [13, 5.5]          # inches
dpi: 150

sigma: 1                 # an archetype with a separatrix: (+1, -1) or (-1, +1)
gamma: -1
axis: 0                  # or 1, 2, 3: that principal axis of a torque-free body instead,
# moments: [8, 5, 3]     # with its moments (then no sigma, gamma); sides: trapped C1 > C3,
                         # crossing C3 > C1, distance delta = 1 - Cmin/Cmax
# sides: [trapped, crossing]   # default: every side the archetype has ((-1, +1): trapped)
distance_range: [1e-8, 0.3]    # |eps - eps_sep|, log grid, below 0.5
ridges: 7
frequency_max: 8         # the frequency axis, backbone units
weight_floor: 1e-6       # the bottom of the log weight axis
azimuth: -68             # camera, degrees
elevation: 40
