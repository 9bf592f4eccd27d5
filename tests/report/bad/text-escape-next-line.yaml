# expect: 3:8: expected text without control characters, got invalid UTF-8 byte 0x85 in 'next\x85line'
kind: archetypes
title: "next\Nline"
