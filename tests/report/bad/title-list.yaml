# expect: 3:8: expected 'title' to be text, got a list of 2 items
kind: wick
title: [Wick, rotation]
