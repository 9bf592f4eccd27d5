# expect: 5:11: a ':' where no value can start
kind: validation
cases:
  - sigma: 1
     gamma: -1
    epsilon: 0.5
