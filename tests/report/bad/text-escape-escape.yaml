# expect: 3:9: expected text without control characters, got U+001B in '\x1b[31mred'
kind: archetypes
author: "\e[31mred"
