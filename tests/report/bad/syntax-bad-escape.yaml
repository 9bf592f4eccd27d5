# expect: 3:15: unknown escape character: q
kind: wick
title: "bad \q escape"
