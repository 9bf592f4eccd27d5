// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Animated GIF encoding with giflib 5.2, in memory. One frame at a time:
//
//     video::GifEncoder gif(960, 540, 30);      // 30 frames a second
//     for (...) gif.add(frame);                 // a video::Frame of 960x540
//     std::string bytes = gif.finish();
//
// Each frame gets its own 256-colour palette, made of the whole frame and the frame indexed
// through it on the thread that prepares it (detail/gif_palette.hpp: a median cut, each
// entry then set to the exact mean of the pixels it stands for, so a plot's flat colours
// come out unchanged); only the rectangle that changed since the previous frame is stored.
// Translucent pixels are composited onto an opaque background first (GIF has 1-bit
// transparency only). The bytes depend only on the frames and options: no time, no
// comment. giflib costs a program nothing at start-up, so no module. Costs at 960x540 in
// docs/design.md §4.
//
// Delays are whole centiseconds, so each frame ends at its exact time rounded: frame k
// lasts round(100 (k + 1) / fps) - round(100 k / fps) cs, and at 30 fps the delays run
// 3, 4, 3, 3, 4, 3, ... and the clip lasts frames / fps seconds, as the MP4 does (100 / fps
// rounded, 3 cs, played it at 33.3 fps). Browsers play delays under 2 cs as 10 cs: above
// 50 fps every frame lasts 2 cs.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "video/animation.hpp"

namespace quartic::video {

struct GifOptions {
    // The Netscape 2.0 loop count: 0 loops forever, n > 0 asks for n repeats (browsers
    // differ on whether the first play counts), -1 writes no loop extension (play once).
    int loop_count = 0;
    // Translucent pixels are composited onto this colour (0x..RRGGBB; the top byte is ignored).
    std::uint32_t background = 0xffffffff;
    // Store only the bounding rectangle of the pixels that differ from the previous
    // frame (disposal "do not dispose"); false stores every frame whole.
    bool crop_unchanged = true;
};

// The delay of frame k at fps frames a second, in centiseconds (above).
int gif_delay(int k, int fps);

class GifEncoder final : public AnimationWriter {
public:
    // Sizes in 1..65535, fps in 1..240. Throws Error for values outside these ranges.
    GifEncoder(int width, int height, int fps, const GifOptions& options = {});
    ~GifEncoder() override;
    GifEncoder(GifEncoder&&) noexcept;
    GifEncoder& operator=(GifEncoder&&) noexcept;

    using AnimationWriter::add;
    // Composites the frame, makes its palette and indexes it, the whole frame (the
    // rectangle stored depends on the frame before: add finds it and crops to it).
    std::unique_ptr<PreparedFrame> prepare(const Frame& frame, int k) const override;
    void add(std::unique_ptr<PreparedFrame> frame) override;
    std::string finish() override;
    int frame_count() const override;

private:
    struct State;
    std::unique_ptr<State> state_;
};

}  // namespace quartic::video
