kind: !!str archetypes
