# expect: 3:13: got a quoted string that is not closed (it runs to the end of the file)
kind: wick
title: "Wick