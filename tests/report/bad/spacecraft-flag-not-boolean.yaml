# expect: 6:12: expected 'envelopes' to be true or false, got the string 'yes'
# expect: 7:21: expected 'numerical_spectrum' to be true or false, got 1
kind: spacecraft
columns:
  - {C1: 1, T: 8}
envelopes: yes
numerical_spectrum: 1
