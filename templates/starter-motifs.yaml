# Starter experiment: two motifs, one structure (the paper's closing remark). The
# pendulum theta'' + omega0^2 sin(theta) = 0 and the double well (+1,-1), each inside its
# separatrix, just across it and well across: the motion against RK4, the lines on a log
# scale with their envelope and parity, and the kernels at the separatrices in omega/Omega_L.
# Copy this file, edit it, and run:  quartic-report run my-motifs.yaml
# The full reference is templates/SCHEMA.md.

kind: motifs

title: Two motifs, one structure
size: [13, 7.6]          # inches
dpi: 150

omega0: 1                # the pendulum's omega0
pendulum_inside: 0.5     # E/(2 omega0^2): libration below 1, rotation above
pendulum_near: 1.0001
pendulum_across: 4
quartic_inside: -0.25    # epsilon of (+1,-1): trapped in a well below 0, crossing above
quartic_near: 1e-4
quartic_across: 1
window: 30               # the time axis in Omega_L t (pendulum omega0 t)
frequency_max: 6         # the frequency axes in omega/Omega_L (pendulum omega/omega0)
samples: 801
markers: 41
harmonics: 6             # lines per motion listed in the JSON
kernel_samples: 241
# dt: 1e-3
