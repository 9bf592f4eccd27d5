# expect: -: expected a mapping with 'kind', got only comments (no YAML document)
# This experiment was left blank.
