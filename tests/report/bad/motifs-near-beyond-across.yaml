# expect: 4:1: expected 'pendulum_across' farther across the separatrix than 'pendulum_near' = 5, got 4
kind: motifs
pendulum_near: 5
pendulum_across: 4
