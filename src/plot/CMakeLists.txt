# The 2D figure model and its Cairo/Pango renderer: knows nothing of physics.
