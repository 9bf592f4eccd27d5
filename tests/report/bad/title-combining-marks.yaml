# expect: 5:8: expected text with at most 30 combining marks in a row (stream-safe, Unicode UAX #15), got 31
# Shaping a cluster costs the square of its length: a letter and 1e5 accents rendered
# for minutes while check said ok.
kind: archetypes
title: "a\u0301\u0301\u0301\u0301\u0301\u0301\u0301\u0301\u0301\u0301\u0301\u0301\u0301\u0301\u0301\u0301\u0301\u0301\u0301\u0301\u0301\u0301\u0301\u0301\u0301\u0301\u0301\u0301\u0301\u0301\u0301"
