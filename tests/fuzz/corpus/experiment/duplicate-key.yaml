"kind": "wick"
"kind": "wick"
