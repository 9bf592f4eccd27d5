# Starter experiment: the timing of the Dzhanibekov flip against the distance to the
# separatrix, delta = 1 - C3/C1: the flip interval T/2 and the fraction of the period the
# intermediate axis spends on its plateau (|omega2| >= plateau_level * max|omega2|),
# spectral lines against RK4 dots (the RK4 flip interval from the sign changes of omega2).
# Copy this file, edit it, and run:  quartic-report run my-flips.yaml
# The full reference is templates/SCHEMA.md.

kind: flip_timing

title: Flip interval and plateau near the separatrix
size: [8, 4.5]
dpi: 150

C1: 1                       # the normalized form: y(0) on the plateau, C3 = C1 (1 - delta)
moments: [8, 5, 3]          # decreasing; [8, 5, 3] has exact binary scalings
distance_range: [1e-8, 0.5] # delta, on a logarithmic grid, within [1e-12, 1)
samples: 25
plateau_level: 0.9          # strictly between 0 and 1
rk4: true                   # measure with RK4 as well
rk4_steps: 16384            # RK4 steps per period
