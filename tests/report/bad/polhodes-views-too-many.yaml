# expect: 3:8: expected 'views' to be a list of 1 to 3 views, got a list of 4 items
kind: polhodes
views: [{azimuth: 0}, {azimuth: 90}, {azimuth: 180}, {azimuth: 270}]
