kind: wick
