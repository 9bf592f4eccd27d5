#pragma once
// Animated GIF encoding with giflib 5.2, in memory. One frame at a time:
//
//     plot::GifEncoder gif(960, 540, 4);        // 4 cs a frame (25 fps)
//     for (...) gif.add(frame);                 // plot::Raster of 960x540
//     std::string bytes = gif.finish();
//
// or all at once: encode_gif(frames, 4). Each frame gets its own 256-colour palette
// (GifQuantizeBuffer's median cut, each entry then set to the exact mean of the pixels
// it stands for, so a plot's flat colours come out unchanged); only the rectangle that
// changed since the previous frame is stored. Translucent pixels are composited onto an
// opaque background first (GIF has 1-bit transparency only). The bytes depend only on
// the frames and options: no time, no comment. Costs at 960x540 in docs/design.md §4.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "plot/raster.hpp"

namespace quartic::plot {

struct GifOptions {
    // The Netscape 2.0 loop count: 0 loops forever, n > 0 asks for n repeats (browsers
    // differ on whether the first play counts), -1 writes no loop extension (play once).
    int loop_count = 0;
    // Translucent pixels are composited onto this colour (ARGB32; its alpha is ignored).
    std::uint32_t background = argb32(255, 255, 255);
    // Store only the bounding rectangle of the pixels that differ from the previous
    // frame (disposal "do not dispose"); false stores every frame whole.
    bool crop_unchanged = true;
};

class GifEncoder {
public:
    // delay_centiseconds in 2..65535: browsers play shorter delays as 10 cs. Sizes in
    // 1..65535. Throws Error for values outside these ranges.
    GifEncoder(int width, int height, int delay_centiseconds, const GifOptions& options = {});
    ~GifEncoder();
    GifEncoder(GifEncoder&&) noexcept;
    GifEncoder& operator=(GifEncoder&&) noexcept;

    // Encodes one frame of the constructor's size (Error otherwise, naming the frame).
    void add(const Raster& frame);
    // The GIF file; throws Error when no frame was added. The encoder is spent after it.
    std::string finish();

    int frame_count() const;

private:
    struct State;
    std::unique_ptr<State> state_;
};

// All frames at once; throws Error for an empty list or frames of different sizes.
std::string encode_gif(const std::vector<Raster>& frames, int delay_centiseconds,
                       int loop_count = 0);

}  // namespace quartic::plot
