kind: separatrix
t_end: 1
samples: 10
