# expect: 3:1: expected 'moments' only with an axis 1, 2 or 3, got it with axis 0 (the archetype's ridges)
kind: spectral_landscape
moments: [8, 5, 3]
