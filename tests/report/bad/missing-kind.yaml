# expect: 2:1: expected key 'kind' (one of archetypes, validation, separatrix, wick), got a mapping without it
title: Archetypes
dpi: 150
