# expect: 5:5: expected body 1 to be a body with a finite period off the separatrix E = L²/(2 I2), got quartic::core::dzhanibekov_gap: needs a finite period T above 2π/√C1
kind: polhodes
moments: [8, 5, 3]
bodies:
  - {T: 5}
