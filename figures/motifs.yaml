# Two motifs, one structure: the paper's closing remark. The pendulum
# theta'' + omega0^2 sin(theta) = 0 and the double well (+1, -1), each inside its
# separatrix, just across it and well across: the motion against RK4, the lines on a log
# scale with their envelopes and parity, and at the right the continuum kernels at the
# separatrices in omega/Omega_L (eq:spectral_sep): 1/cosh for both motifs, 1/sinh for the
# quartic's (-1, +1).
kind: motifs
title: "Two motifs, one structure: the pendulum beside the double well (+1, −1)"
author: quartic-report
caption: >-
  Both motifs have one clock Ω0 = 2π/T, lines selected by parity (odd n inside the
  pendulum's separatrix and over the double well's barrier, DC + even n in rotation and
  inside one well) and, at the separatrix, the continuum kernel 1/cosh(πω/(2 Ω_L)) that
  the near-separatrix lines read; they differ in what carries the comb (the pendulum's
  rate θ′, the quartic's position q) and in the quartic's second kernel 1/sinh of
  (−1, +1), which the pendulum, without a class 2, lacks.
size: [13, 7.6]
dpi: 150
omega0: 1
pendulum_inside: 0.5
pendulum_near: 1.0001
pendulum_across: 4
quartic_inside: -0.25
quartic_near: 1e-4
quartic_across: 1
window: 30
frequency_max: 6
