# Starter experiment: the attitude of torque-free bodies in 3D (docs/design.md §2,
# "Attitude of a torque-free body"). A filmstrip of each body at `frames` instants: the
# body drawn at the proportions its moments come from, its principal axes as arrows
# (red, green, blue: major, intermediate, minor, as in Fig. 2), the angular momentum L
# fixed in space (up), a faint trail of one axis tip; under it a row of omega(t).
# Copy this file, edit it, and run:  quartic-report run my-attitude.yaml
# The full reference is templates/SCHEMA.md.

kind: attitude

title: Torque-free attitude
caption: ""
author: ""
size: [10, 4.5]          # inches
dpi: 150
tolerance: 1e-9          # largest angle (rad) between the exact and the RK4 attitude

# One to three bodies, each omega: [w1, w2, w3] (rad per unit time, along the body axes
# x, y, z) and exactly one of
#   moments: [I1, I2, I3]              drawn as the uniform box with these moments
#   box: [a, b, c] with mass: m        a solid box, edges along x, y, z
#   t_handle: {handle: {mass, radius, length}, shaft: {mass, radius, length}}
#                                      Dzhanibekov's wing nut: the handle along x, the
#                                      shaft along z
#   spacecraft: {bus: {mass, size: [x, y, z]},
#                panels: {mass, width, length, thickness, offset, axis}}
#                                      a box bus and two panels at +-offset along axis
#                                      (1, 2 or 3; default 2)
# `label` is optional. The motion must have a period: not the separatrix E = L^2/(2 I2).
bodies:
  - label: T-handle
    t_handle:
      handle: {mass: 0.1, radius: 0.01, length: 0.1}
      shaft: {mass: 0.1, radius: 0.01, length: 0.06}
    omega: [5, 0.01, 0.01]   # about the handle, the intermediate axis: it flips

frames: 6                # 3D panels per body, at t = (i + 1/2) span / frames
periods: 1               # the span, in periods T of each body
trail: 3                 # the principal axis whose tip leaves a trail (0: none)
omega_row: true          # omega1, omega2, omega3(t) under the filmstrip
samples: 400             # points of the omega lines per body
arrangement: rows        # rows (bodies one under another) or columns (side by side)
azimuth: 35              # camera: degrees about L
elevation: 20            # camera: degrees above the plane normal to L
# dt: 1e-3               # the RK4 step of the reference (default: the core's choice)
animation: []            # [gif], [mp4] or [gif, mp4]: NAME.gif, NAME.mp4
animation_frames: 120
animation_fps: 30
animation_width: 960     # pixels (even for mp4)
animation_height: 540
animation_periods: 1
