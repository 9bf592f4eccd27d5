# expect: 3:1: expected one YAML document, got a second one
kind: archetypes
---
kind: wick
