# expect: 3:7: expected 'axis' to be an integer from 0 to 3, got 4
kind: spectral_landscape
axis: 4
