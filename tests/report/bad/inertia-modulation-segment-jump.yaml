# expect: 10:5: expected 'schedule' of row 1 to be a schedule the body can follow, got quartic::core::ShapeSchedule: needs each segment to start where the one before ends; got p0 = 0.5 after p1 = 1
kind: inertia_modulation
rows:
  - sweep: tip_masses
    moments: [5, 4, 2]
    axis: 1
    mass: 0.75
    omega: [1, 0.02, 0.03]
    schedule:
    - {t0: 2, t1: 6, p0: 0, p1: 1}
    - {t0: 8, t1: 9, p0: 0.5, p1: 1}
    t_end: 20
