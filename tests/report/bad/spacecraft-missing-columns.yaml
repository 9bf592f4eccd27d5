# expect: 2:1: expected key 'columns' (a list of 1 to 6 columns), got a mapping without it
kind: spacecraft
rows: [time]
