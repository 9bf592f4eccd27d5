# expect: 4:9: expected case 1 to be a mapping such as {sigma: 1, gamma: -1, epsilon: -0.25}, got 1
# expect: 4:12: expected case 2 to be a mapping such as {sigma: 1, gamma: -1, epsilon: -0.25}, got the string 'two'
kind: validation
cases: [1, two]
