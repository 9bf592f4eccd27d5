# expect: 4:37: expected case 1 to be a motion the core can compute, got its parameters A0, zeta overflow a double
kind: validation
cases:
  - {c4: 1e308, c2: -1e308, energy: 1e308}
