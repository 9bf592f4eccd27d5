# expect: 3:8: got a character that cannot start a value ('@' and '`' are reserved)
kind: wick
title: @home
