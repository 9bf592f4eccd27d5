# expect: 3:15: got text where a key or the end of the mapping should be
kind: wick
title: "Wick" rotation
