# The Wick rotation t → iτ of every bound regime (Discussion, extended beyond Fig. S1).
kind: wick_pairs
title: "Wick rotation across the taxonomy: every bound regime in imaginary time"
author: quartic-report
caption: >-
  Each row: left, a bound motion over one period T (its clock Ω0); middle, its
  imaginary-time image, the even branches q(iτ) bouncing and the odd ones −i q(iτ)
  transiting on the image archetype, closed form (real Jacobi functions of the
  complementary modulus) with RK4 dots of the image equation, running away at
  τ* = κ/Ω_L (dashed); right, the real-time spectrum with the line (4Ω0/ζ) e^{−ωτ*}:
  the harmonics decay at the distance to the imaginary-time singularity. The harmonic
  archetype has τ* = ∞ (cosh and sinh, Fig. S1): one line, at n = 1. Last row: Ω_L τ*
  measured by the RK4 escape (|Q| = 10⁸) against κ read off the real-time coefficients,
  for a sweep of energies in each regime, and the square where the points crowd,
  enlarged: the separatrices at κ = π/2 and the pure quartic, whose κ = K′(1/√2) at
  every energy.
size: [13, 16]
dpi: 150
rows:
  - {regime: single_well, epsilon: 0.5}
  - {regime: pure_quartic, epsilon: 1}
  - {regime: double_well_over, epsilon: 0.3}
  - {regime: double_well_inside, epsilon: -0.2}
  - {regime: barrier_well, epsilon: 0.2}
  - {regime: harmonic, epsilon: 1}
