# Fig. 1 of the paper: the nine archetypes (σ, γ) ∈ {-1, 0, +1}² of the quartic
# backbone V(q) = σ q⁴/2 + γ q² (eq:quartic_backbone).
kind: archetypes
title: Nine irreducible quartic archetypes
author: quartic-report
caption: >-
  The nine archetypes (σ, γ) ∈ {−1, 0, +1}² of the quartic backbone. Shaded: the bound
  archetypes; dashed: the energy range of oscillatory motion; separatrix energies are
  labelled. The four lower-right archetypes run away (q → ±∞).
size: [10, 6]
dpi: 150
q_range: [-1.5, 1.5]
v_range: [-1, 1]
