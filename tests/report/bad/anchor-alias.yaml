# expect: 4:5: expected plain values (no anchors or aliases), got anchor '&well'
# expect: 5:5: expected plain values (no anchors or aliases), got alias '*well'
cases:
  - &well {sigma: 1, gamma: -1, epsilon: -0.25}
  - *well
kind: validation
