kind: wick
title: "ÿ"
