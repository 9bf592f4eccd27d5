# expect: 5:5: expected column 1 to be a periodic motion, got the Dzhanibekov separatrix C1 = C3 (E = L²/(2 I2)): it has no period and no lines
# Moments (8, 5, 3) scale exactly: y = (0.6, 0.8, 0.6) is C1 = C3 = 1 in doubles.
kind: spacecraft
columns:
  - {moments: [8, 5, 3], omega: [0.6, -1.6, 1.2]}
