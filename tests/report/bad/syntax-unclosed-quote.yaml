# expect: 3:8: got a quoted string that is not closed
kind: wick
title: "Wick rotation
energy: 1
