# expect: 3:16: got binary data (invalid UTF-8 byte 0xe9)
kind: wick
title: CafÃ© café
