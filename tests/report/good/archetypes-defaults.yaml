# Only the kind: every other key takes its default.
kind: archetypes
