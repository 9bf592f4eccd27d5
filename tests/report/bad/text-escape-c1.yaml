# expect: 3:8: expected text without control characters, got U+0085 in 'x\u0085y'
kind: archetypes
title: "x\u0085y"
