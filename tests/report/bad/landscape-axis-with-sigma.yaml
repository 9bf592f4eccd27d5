# expect: 4:1: expected no 'sigma' with axis 2 (the ridges are then the body's), got it
kind: spectral_landscape
axis: 2
sigma: 1
