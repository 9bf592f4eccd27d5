# expect: 8:1: expected at most 1.07e+09 bytes held at once per experiment
# 60 frames are within the pixel budget, but 4K frames on four workers with x264's
# lookahead hold more than 1 GiB (1.10 GB measured for MP4 alone).
kind: attitude
bodies:
  - {moments: [3, 2, 1], omega: [1, 0.5, -0.7]}
animation: [gif, mp4]
animation_width: 3840
animation_height: 2160
animation_frames: 60
