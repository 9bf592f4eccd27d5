kind: wick
---
kind: wick
