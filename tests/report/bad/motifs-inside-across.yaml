# expect: 4:18: expected 'pendulum_inside' to be a number above 0 and below 1, got 1.2
# expect: 5:17: expected 'quartic_inside' to be a number above -0.5 and below 0, got 0.1
kind: motifs
pendulum_inside: 1.2
quartic_inside: 0.1
