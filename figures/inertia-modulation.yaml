# Control via inertia modulation (sec:spacecraft, "Parity selection gives engineering
# leverage", B): three bodies whose masses move while they tumble, one for each of the
# paper's claims. The masses move symmetrically along a body axis (the families of
# harmonic_map), so the principal axes stay and only the moments change; RK4 integrates
# I w' = -dI/dt w - w x (I w) with L fixed in space, and every sample has the taxonomy of
# its instant: delta = 2 E I_mid / L^2 - 1, the clock T and the axis that carries the DC
# term. Row 1: two tip masses slide out along axis 1 of (5, 4, 2), spinning nearly about
# axis 1; I2 passes I1 (the moments end (5, 5.5, 3.5)), axis 1 becomes the intermediate
# axis and the body starts to flip. Row 2: a body flipping every 8.4 near the separatrix on
# the minor axis's side; rods extended along axis 2 during a flip, while L lies near axis 1,
# take energy out and carry the state across delta = 0 to a wobble about the major axis 1,
# which now carries the DC term: the flips stop. Row 3: tip masses along axis 3 bring a
# flipping body closer to the separatrix without crossing it; its flip interval doubles.
# Under each row three 3D views of the body (its masses where they are, L up), and the
# animation of all three.
kind: inertia_modulation
title: Inertia modulation moves a tumbling body through the taxonomy
author: quartic-report
caption: >-
  Three bodies change their moments while they tumble (masses moved symmetrically along a
  body axis, grey: the deployment). Left: ω1, ω2, ω3 from RK4 of I ω' = −İ ω − ω × (I ω),
  diamonds at the flips, where the intermediate axis swings from near +L to near −L (L_mid
  = I_mid ω_mid changes sign between extremes of |L_mid|/|L| ≥ 1/√2). Middle: the distance
  δ = 2E I_mid/L² − 1 to the separatrix; below 0 the major axis carries the DC term, above 0
  the minor one. Right: the clock T(t), T/2, the spacing of successive flips, and RK4's
  flip interval after the deployment against T/2 of the final shape. Under each row, the
  body before, during and after the deployment, its masses where they are and L up (the
  attitude integrated with ω). Top: tip masses on axis 1 raise I2 past I1, so the spin about
  axis 1 becomes a spin about the intermediate axis and ω1 begins to flip between +1 and −1,
  every 29.9. Middle: a body flipping every 8.4 about the minor axis 3 extends rods on axis
  2 during a flip; the state crosses δ = 0 (T passes through infinity) to δ = −0.245 and
  wobbles about axis 1, which now carries the DC term (ω1 settles near −0.5): |L_mid|/|L|
  stays below 0.64 and the flips stop. Bottom: tip masses on axis 3 bring a flipping body
  toward the separatrix on the same side; its flip interval doubles, 8.34 to 16.72. |Iω|
  is kept to 1e-10 and E changes by the work −½ ωᵀ İ ω of the internal forces.
size: [12, 16]
dpi: 150
samples: 1001
animation: [gif, mp4]
animation_height: 900
rows:
  - label: Toward the separatrix
    sweep: tip_masses
    moments: [5, 4, 2]
    axis: 1
    mass: 0.75
    omega: [1, 0.2, 0.25]
    schedule: [{t0: 5, t1: 15, p0: 0, p1: 1, ramp: smoothstep}]
    t_end: 100
  - label: Away from it, the DC term handed over
    sweep: rods
    moments: [5, 4, 2]
    axis: 2
    mass: 2.7
    omega: [0.3, 1, 0.55]
    schedule: [{t0: 24, t1: 32, p0: 0, p1: 1, ramp: smoothstep}]
    t_end: 100
  - label: Tuning the flip interval
    sweep: tip_masses
    moments: [5, 4, 2]
    axis: 3
    mass: 0.583
    omega: [0.45, 1, 0.2]
    schedule: [{t0: 30, t1: 40, p0: 0, p1: 0.85, ramp: linear}]
    t_end: 120
