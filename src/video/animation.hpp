// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What the animation writers share (gif.hpp, mp4.hpp): a frame as they take it, and the
// interface, add a frame and finish to the file's bytes.
//
//     std::unique_ptr<video::AnimationWriter> out = std::make_unique<video::GifEncoder>(960, 540, 30);
//     for (...) out->add(frame);
//     std::string bytes = out->finish();
#include <cstddef>
#include <cstdint>
#include <string>

namespace quartic::video {

// Cairo ARGB32 pixels (premultiplied alpha, native endian), rows top-down and `stride`
// bytes apart: the layout of plot::Raster, which this layer does not know. Not owned.
struct Frame {
    const std::uint32_t* argb = nullptr;
    int width = 0, height = 0;
    std::ptrdiff_t stride = 0;  // >= 4 * width
};

class AnimationWriter {
public:
    virtual ~AnimationWriter() = default;
    // One frame of the writer's size; throws Error for another size, null pixels or a
    // short stride, naming the frame.
    virtual void add(const Frame& frame) = 0;
    // The file; throws Error when no frame was added. The writer is spent after it.
    virtual std::string finish() = 0;
    virtual int frame_count() const = 0;
};

// Checks a frame against the writer's size (`who` names the writer in the message).
void check_frame(const char* who, const Frame& frame, int index, int width, int height);

}  // namespace quartic::video
