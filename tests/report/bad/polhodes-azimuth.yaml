# expect: 4:15: expected 'azimuth' of view 1 to be a number from -360 to 360, got 400
kind: polhodes
views:
  - {azimuth: 400}
