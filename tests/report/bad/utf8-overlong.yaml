# expect: 3:8: got binary data (invalid UTF-8 byte 0xc0)
kind: wick
title: À¯
