# expect: 3:12: got binary data (byte 0x07)
kind: wick
title: bell
