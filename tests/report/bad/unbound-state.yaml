# expect: 6:9: expected case 1 to be a bound periodic motion, got unbound motion: x0 = 1.3 lies outside the barriers of (-1,+1) at ±1
kind: validation
cases:
  - c4: -0.5
    c2: 1
    x0: 1.3
    v0: 0
