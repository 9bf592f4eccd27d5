# expect: 3:7: expected 'size' to be a list of 2 numbers [width_in, height_in], got 10
kind: wick
size: 10
