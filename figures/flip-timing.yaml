# The timing of the Dzhanibekov flip against the distance δ = 1 - C3/C1 to the separatrix
# (sec:spacecraft, "The intermediate component has no DC bias"): the flip interval T/2
# grows like 2 ln(4/√δ)/√C1 and the plateau, |ω2| >= 0.9 max|ω2|, takes a growing share
# of the period. Spectral values (lines) against RK4 (dots, the flip interval from the
# sign changes of ω2).
kind: flip_timing
title: Flip interval and plateau fraction near the separatrix
author: quartic-report
caption: >-
  Left: the flip interval T/2 against δ = 1 − C3/C1 (C1 = 1). Right: the fraction of the
  period with |ω2| ≥ 0.9 max|ω2|, 1 − F(arcsin 0.9, k)/K(k). Lines: spectral; dots: RK4
  with 16384 steps per period; dashed: the separatrix asymptote 2 ln(4/√δ)/√C1.
size: [8, 4.5]
dpi: 150
C1: 1
moments: [8, 5, 3]
distance_range: [1e-8, 0.5]
samples: 25
plateau_level: 0.9
rk4: true
rk4_steps: 16384
