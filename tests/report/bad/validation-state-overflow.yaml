# expect: 4:24: expected case 1 to have a finite energy, got x0 = 1e+200, v0 = 0: quartic::core::energy: the energy of (x, v)
kind: validation
cases:
  - {c4: 1, c2: 1, x0: 1e200, v0: 0}
