# expect: 3:10: expected text without control characters, got U+0007 in '\x07'
kind: archetypes
caption: "\x07"
