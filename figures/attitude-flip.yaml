# The Dzhanibekov flip you can see: a T-handle (the wing nut of Dzhanibekov's 1985
# flight) spun about its handle, the intermediate axis, very near the separatrix. The
# handle (green arrow) lies along +L, then along -L half a period later, then along +L
# again: the flip every half period. L (black) stays fixed in space.
kind: attitude
title: "The Dzhanibekov flip: a T-handle spun about its intermediate axis"
caption: >-
  A T-handle (handle 0.1 kg, radius 1 cm, length 10 cm along x; shaft 0.1 kg, radius
  1 cm, length 6 cm along z) spun at 5 rad/s about the handle with a small
  perturbation: the handle is the intermediate principal axis and the motion lies close
  to the separatrix. Of the YAML's axes, y is axis 1 (major), x axis 2 (intermediate)
  and z axis 3 (minor), as the arrows, the legend and ω(t) name them. Eight instants across one period, each drawn from the exact
  attitude (Landau & Lifshitz §37 from the spectral ω); the handle's axis (green) points
  up along L, then down, then up again. Under the filmstrip, ω(t) in rad/s cut into one
  piece per panel, each on its own time axis in seconds.
size: [14, 4.6]
frames: 8
periods: 1
trail: 3
bodies:
  - label: T-handle
    t_handle:
      handle: {mass: 0.1, radius: 0.01, length: 0.1}
      shaft: {mass: 0.1, radius: 0.01, length: 0.06}
    omega: [5, 0.01, 0.01]
animation: [gif, mp4]
