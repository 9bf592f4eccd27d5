# expect: 5:30: expected 'elevation' of view 2 to be a number from -85 to 85, got 90
kind: polhodes
views:
  - {azimuth: 35, elevation: 25}
  - {azimuth: 35, elevation: 90}
