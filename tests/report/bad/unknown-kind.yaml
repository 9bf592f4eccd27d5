# expect: 2:7: expected 'kind' to be one of archetypes, validation, separatrix, wick, spacecraft, harmonic_map, flip_timing, got unknown kind 'tumbling'
kind: tumbling
