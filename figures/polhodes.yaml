# Polhodes of the Fig. 2 body (moments 8, 5, 3): the momentum sphere |L| = 1 in the body
# frame cut by the energy ellipsoids (Landau & Lifshitz §37, Fig. 50). Each curve is the
# body's own L(t) over one period from the spectral omega(t): red about axis 1 (C1 > C3),
# blue about axis 3 (C3 > C1), black the separatrix E = L^2/(2 I2) through +-axis 2. The
# three bodies of Fig. 2 (C1 = 1, T = 8, 16, 32) drawn thicker, with their direction of
# travel; the T = 32 one hugs the separatrix. Two views and the projection on the 2-3
# plane (looking down axis 1).
kind: polhodes
title: Polhodes of the Fig. 2 body on the momentum sphere
author: quartic-report
caption: >-
  The sphere |L| = 1 in the body frame of the body with moments (8, 5, 3), cut by its
  energy ellipsoids: each polhode is L(t) over one period from the spectral ω(t), red
  where it circles the major axis 1 (C1 > C3, the DC term on axis 1), blue where it
  circles the minor axis 3 (C3 > C1), black the separatrix E = L²/(2 I2), two great
  circles through ±axis 2. Thick: the three bodies of Fig. 2 (C1 = 1, T = 8, 16, 32),
  cones along their direction of travel. Right: the same curves projected on the 2-3
  plane.
size: [14, 4.8]
dpi: 150
tolerance: 1e-12
moments: [8, 5, 3]
count: 10
bodies:
  - {T: 8, label: "Fig. 2: T = 8"}
  - {T: 16, label: "Fig. 2: T = 16"}
  - {T: 32, label: "Fig. 2: T = 32"}
views:
  - {azimuth: 35, elevation: 25}
  - {azimuth: 120, elevation: 15}
projection: 2-3
samples: 480
