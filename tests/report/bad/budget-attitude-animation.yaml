# expect: 6:1: expected at most 1e+09 animation pixels (frames x width x height) per experiment
kind: attitude
bodies:
  - {moments: [3, 2, 1], omega: [1, 0.5, -0.7]}
animation: [gif]
animation_frames: 2000
animation_width: 3840
animation_height: 2160
