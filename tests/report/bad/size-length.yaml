# expect: 3:7: expected 'size' to be a list of 2 numbers [width_in, height_in], got a list of 1 item
kind: archetypes
size: [10]
