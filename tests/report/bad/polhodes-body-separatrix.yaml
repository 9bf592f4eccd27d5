# expect: 5:5: expected body 1 to be a body with a finite period off the separatrix E = L²/(2 I2), got quartic::core::polhode: needs a body with a finite period
kind: polhodes
moments: [8, 5, 3]
bodies:
  - {omega: [1, 0, 2]}
