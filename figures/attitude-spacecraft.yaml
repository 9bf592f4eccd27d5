# A spacecraft (a box bus with two solar panels) in two spins, side by side: about its
# major axis (stable: the axis stays near L, its tip tracing a small cone) and about its
# intermediate axis near the separatrix (the Dzhanibekov flip: that axis turns from +L
# to -L and back each period).
kind: attitude
title: "A spacecraft: a stable spin about the major axis, a near-separatrix spin about the intermediate axis"
caption: >-
  Bus 500 kg, 1.2 × 1.5 × 1.8 m; two panels of 20 kg, 1 m × 4 m × 3 cm, centred at
  ±3 m along y. The moments (642, 198, 570 kg m²) make, of the YAML's axes, x axis 1
  (major), z axis 2 (intermediate) and y (the panels' axis) axis 3 (minor), as the
  arrows, the legend and ω(t) name them. Left: a spin of 0.5 rad/s about x with a small
  wobble; right: 0.5 rad/s about z with a small perturbation, close to the separatrix.
  Four instants across one period of each; L fixed in space (black), the trail of the
  major-axis tip.
size: [16, 5.2]
frames: 4
periods: 1
trail: 1
arrangement: columns
bodies:
  - label: "stable: spin about axis 1"
    spacecraft:
      bus: {mass: 500, size: [1.2, 1.5, 1.8]}
      panels: {mass: 20, width: 1.0, length: 4.0, thickness: 0.03, offset: 3.0, axis: 2}
    omega: [0.5, 0.03, 0.05]
  - label: "flipping: about axis 2"
    spacecraft:
      bus: {mass: 500, size: [1.2, 1.5, 1.8]}
      panels: {mass: 20, width: 1.0, length: 4.0, thickness: 0.03, offset: 3.0, axis: 2}
    omega: [0.002, 0.002, 0.5]
