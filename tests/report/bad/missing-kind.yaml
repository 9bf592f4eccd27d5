# expect: 2:1: expected key 'kind' (one of archetypes, validation, separatrix, wick,
title: Archetypes
dpi: 150
