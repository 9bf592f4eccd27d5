# expect: 4:5: expected body 1 to have a period (the filmstrip spans periods of it), got a constant ω (a spin about a symmetry axis, or three equal moments)
kind: attitude
bodies:
  - {box: [1, 1, 1], mass: 1, omega: [0.3, 0.1, 1]}
