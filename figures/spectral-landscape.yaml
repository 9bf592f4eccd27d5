# The discrete-to-continuum transition at the (+1, -1) separatrix (eq:spectral_sep,
# eq:proof_sep_limit) as a 3D waterfall: seven energies approaching eps = 0 from the
# trapped side (inside a well: the even cosine series with its DC term) and from the
# crossing side (over the barrier: the odd cosine series). Each ridge carries sticks at
# n Omega0 with heights log10 |c_n|; the translucent surface is the continuum kernel
# 2 Omega0 / cosh(kappa Omega / Omega_L) through their tops. Towards the separatrix the
# comb tightens (Omega0 -> 0) while the kernel keeps its shape (kappa -> pi/2).
kind: spectral_landscape
title: "The spectral landscape of (+1, −1) approaching its separatrix ε = 0"
author: quartic-report
caption: >-
  Each ridge is one energy at distance |ε| from the separatrix of (+1, −1) (log axis, the
  separatrix at the back); sticks at the harmonics nΩ0 with heights log10 |c_n| (inside a
  well: even n and the DC term drawn as c0 = 2 dc at Ω = 0; over the barrier: odd n). The
  translucent surface is the continuum kernel 2Ω0/cosh(κΩ/Ω_L) through the sticks' tops.
  As ε → 0 the comb tightens (Ω0 → 0) while the kernel keeps its shape (κ → π/2).
size: [14, 6]
dpi: 150
sigma: 1
gamma: -1
distance_range: [1e-8, 0.3]
ridges: 7
frequency_max: 8
weight_floor: 1e-6
azimuth: -68
elevation: 40
