// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// H.264 MP4 encoding in memory, one frame at a time:
//
//     video::Mp4Encoder mp4(960, 540, 30);       // even sizes, 30 frames a second
//     for (...) mp4.add(frame);                  // a video::Frame of 960x540
//     std::string bytes = mp4.finish();
//
// Frames are Cairo ARGB32 (animation.hpp); translucent pixels are composited onto an
// opaque background. Encoded by libx264 through libavcodec as yuv420p (BT.709, limited
// range, tagged), High profile, in an MP4 from libavformat. The libav* code is a module,
// quartic_video_mp4.so, loaded when the first encoder opens (open, or its first frame:
// linking libav* costs a program ~70 ms of start-up and 17 MB even unused, docs/design.md
// §4) and found as plugin/loader.hpp says: `$QUARTIC_VIDEO_MODULE` alone if set, else where `install` puts it relative to the
// executable (EXE_DIR/../lib/quartic-report/), else (for the build tree's programs) the
// build tree's copy. The same frames and options give the same bytes: one x264 thread,
// bit-exact flags, no dates or version tags in the container.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "video/animation.hpp"

namespace quartic::video {

struct Mp4Options {
    // x264 constant rate factor, 0 (lossless) .. 51; ~18 is visually lossless for plots.
    int crf = 20;
    // An x264 preset, "ultrafast" .. "placebo". ultrafast: the 120 frames of
    // attitude-flip in 0.17 s of CPU against veryfast's 0.40, as close to the drawn frames
    // (mean SSIM), 1.8 times the bytes (the measured curve: docs/design.md §4).
    std::string preset = "ultrafast";
    // x264 threads, 1..16: a fixed number, never the machine's core count, because x264's
    // output depends on it (each count is deterministic). 2: 120 busy 960x540 frames take
    // about 0.6 of the time of 1 on two cores (docs/design.md §4).
    int threads = 2;
    // The index (moov) before the media data, so that players can start on a partial
    // download (detail/faststart.hpp); false leaves it at the end, where the muxer wrote it.
    bool faststart = true;
    // Translucent pixels are composited onto this colour (0x..RRGGBB; the top byte is ignored).
    std::uint32_t background = 0xffffffff;
};

class Mp4Encoder final : public AnimationWriter {
public:
    // width and height even (4:2:0 chroma covers 2x2 blocks) in 2..8192; fps in 1..240.
    // Throws Error for anything else. The module is loaded by open (or the first add),
    // which throws ModuleError when it cannot be.
    Mp4Encoder(int width, int height, int fps, const Mp4Options& options = {});
    ~Mp4Encoder() override;
    Mp4Encoder(Mp4Encoder&&) noexcept;
    Mp4Encoder& operator=(Mp4Encoder&&) noexcept;

    // Loads the module and opens x264 with the options, once.
    void open() override;
    using AnimationWriter::add;
    // Converts the frame to yuv420p (composited onto the background, BT.709 limited range).
    std::unique_ptr<PreparedFrame> prepare(const Frame& frame, int k) const override;
    void add(std::unique_ptr<PreparedFrame> frame) override;
    // The MP4 file; throws Error when no frame was added. The encoder is spent after it.
    std::string finish() override;
    int frame_count() const override { return frames_; }

private:
    struct Handle;
    std::unique_ptr<Handle> handle_;  // the module's encoder; null once finished
    int width_ = 0, height_ = 0, frames_ = 0;
    std::uint32_t background_ = 0xffffff;
    bool faststart_ = true;
};

// The path of the module, loading it if needed (ModuleError when it cannot be loaded).
std::string module_path();

}  // namespace quartic::video
