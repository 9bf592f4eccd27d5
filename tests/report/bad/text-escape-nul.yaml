# expect: 3:8: expected text without control characters, got U+0000 in 'a\x00b'
kind: archetypes
title: "a\0b"
