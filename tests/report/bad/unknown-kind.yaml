# expect: 2:7: expected 'kind' to be one of archetypes, validation, separatrix, wick,
kind: tumbling
