# expect: 2:1: expected key 'kind' (one of archetypes, validation, separatrix, wick, spacecraft, harmonic_map, flip_timing, attitude, wick_pairs), got a mapping without it
title: Archetypes
dpi: 150
