# Fig. S1: the Wick rotation τ → iτ maps the harmonic archetype (0, +1) onto (0, −1).
kind: wick
title: "Figure S1. Wick rotation: clock, parity, and continuum"
author: quartic-report
caption: >-
  Left: real-time cos and sin solutions of (0, +1) against their imaginary-time images
  cosh and sinh, Ω0 = √2. Right: the bounce (cosh, ε < 0), the transit (sinh, ε > 0)
  and the separatrix e^{Ω0 τ}/2 of (0, −1), with RK4 dots on the two branches.
size: [10, 5]
dpi: 150
t_range: [-4, 4]
y_range: [-4, 4]
energy: 1
