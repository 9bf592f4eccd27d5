# expect: 2:7: expected 'kind' to be one of archetypes, validation, separatrix, wick, spacecraft, harmonic_map, flip_timing, attitude, wick_pairs, got unknown kind 'tumbling'
kind: tumbling
