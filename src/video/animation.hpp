// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What the animation writers share (gif.hpp, mp4.hpp): a frame as they take it, and the
// interface, add a frame and finish to the file's bytes.
//
//     std::unique_ptr<video::AnimationWriter> out = std::make_unique<video::GifEncoder>(960, 540, 30);
//     for (...) out->add(frame);
//     std::string bytes = out->finish();
//
// Adding is two steps, so that the work that depends on a frame alone runs on the thread
// that drew it (docs/design.md §4): prepare(frame, k) on any thread, any number at once,
// then add(prepared) in order of k on one thread. add(frame) does both.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace quartic::video {

// Cairo ARGB32 pixels (premultiplied alpha, native endian), rows top-down and `stride`
// bytes apart: the layout of plot::Raster, which this layer does not know. Not owned.
struct Frame {
    const std::uint32_t* argb = nullptr;
    int width = 0, height = 0;
    std::ptrdiff_t stride = 0;  // >= 4 * width
};

// A frame as one writer made it ready to add (its composited pixels and palette, its YUV
// planes), independent of the frames before it.
struct PreparedFrame {
    virtual ~PreparedFrame() = default;
    int k = 0;  // the frame's place in the clip
};

class AnimationWriter {
public:
    virtual ~AnimationWriter() = default;
    // Readies what the encoding needs beyond the writer itself (the MP4 writer: its libav
    // module and x264), so that a caller can do it while the first frames are drawn; the
    // first add does it otherwise. Throws what that throws (ModuleError, Error).
    virtual void open() {}
    // What of frame k's encoding depends on the frame alone. Thread-safe: any number at
    // once, on any thread, while add runs. Throws Error for a frame of another size, null
    // pixels or a short stride, naming frame k.
    virtual std::unique_ptr<PreparedFrame> prepare(const Frame& frame, int k) const = 0;
    // The next frame, as this writer's prepare made it (frames in order; Error otherwise).
    // Its buffers are kept for later prepares, so that frames reuse memory.
    virtual void add(std::unique_ptr<PreparedFrame> frame) = 0;
    // One frame of the writer's size: prepare and add.
    void add(const Frame& frame) { add(prepare(frame, frame_count())); }
    // The file; throws Error when no frame was added. The writer is spent after it.
    virtual std::string finish() = 0;
    virtual int frame_count() const = 0;
};

// Checks a frame against the writer's size (`who` names the writer in the message).
void check_frame(const char* who, const Frame& frame, int index, int width, int height);

}  // namespace quartic::video
