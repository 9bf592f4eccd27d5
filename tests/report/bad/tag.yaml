# expect: 3:6: expected an untagged value, got tag '!!float'
kind: archetypes
dpi: !!float 150
