# Starter experiment: a tumbling body whose masses move while it turns. Two tip masses
# slide out along body axis 1 on a schedule; the moments change, the body stays
# torque-free (L fixed in space), and RK4 of I w' = -dI/dt w - w x (I w) shows the body
# carried through the spectral taxonomy: w(t) with the deployment shaded and the flips
# marked, the distance delta = 2 E I_mid / L^2 - 1 to the separatrix with the axis that
# carries the DC term on each side, and the clock T(t) with the flip interval against T/2;
# under them three 3D views of the body, its masses where they are, L up.
# Copy this file, edit it, and run:  quartic-report run my-inertia-modulation.yaml
# The full reference is templates/SCHEMA.md.

kind: inertia_modulation

title: A body that changes its shape while it tumbles
size: [12, 7.5]
dpi: 150

samples: 2001             # per row over [0, t_end], besides every t0 and t1
dt: 0                     # the RK4 step; 0: from the body
separatrix_tolerance: 1e-12
flip_level: 0.70710678118654752  # a flip: L_mid changes sign between |L_mid|/|L| >= this (1/sqrt 2)
filmstrip: true           # three 3D views under each row
animation: []             # [gif, mp4]: NAME.gif, NAME.mp4, the body and w(t) traced
animation_frames: 120
animation_fps: 30
animation_width: 960      # pixels; even for mp4
animation_height: 540
rows:
  - label: Toward the separatrix
    sweep: tip_masses     # moving_mass, rods or tip_masses
    moments: [5, 4, 2]    # the base body
    axis: 1               # the masses move along this body axis
    mass: 0.75            # each tip mass
    hub_radius: 0
    omega: [1, 0.02, 0.03]
    schedule:             # the parameter (here each arm's length) from p0 to p1 over [t0, t1]
      - {t0: 5, t1: 15, p0: 0, p1: 1, ramp: smoothstep}   # linear, smoothstep or cosine
    t_end: 60
    # view_times: [2.5, 10, 37.5]   # the filmstrip's instants (default: before, during, after)
