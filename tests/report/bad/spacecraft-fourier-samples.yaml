# expect: 7:18: expected 'fourier_samples' above 42 (twice the highest harmonic, n = 21, that column 2 shows up to frequency 4), got 32
kind: spacecraft
columns:
  - {C1: 1, T: 8}
  - {C1: 1, T: 32}
frequency_range: [0, 4]
fourier_samples: 32
