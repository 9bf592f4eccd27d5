# expect: 4:5: expected body 1 to have a period (the filmstrip spans periods of it), got the Dzhanibekov separatrix C1 = C3 (E = L²/(2 I2)), whose period is infinite: move ω(0) off it
kind: attitude
bodies:
  - {moments: [3, 2, 1.5], omega: [0.1, 1, 0.2]}
