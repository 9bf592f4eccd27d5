# expect: 3:8: expected 'style' to name a style file, got 'no-such-style.yaml'
kind: archetypes
style: no-such-style.yaml
