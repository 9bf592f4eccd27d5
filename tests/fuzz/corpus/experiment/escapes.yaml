kind: wick
title: "a\x07b\e[2J"
