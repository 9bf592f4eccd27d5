// SPDX-License-Identifier: BSD-3-Clause
#include "video/mp4.hpp"

#include "video/detail/faststart.hpp"
#include "video/detail/frame_pool.hpp"
#include "video/detail/yuv.hpp"
#include "video/error.hpp"
#include "video/module_abi.h"
#include "plugin/loader.hpp"

#include <string>
#include <vector>

// QUARTIC_VIDEO_BUILD_MODULE and QUARTIC_VIDEO_MISSING come from src/video/CMakeLists.txt.

namespace quartic::video {
namespace {

constexpr std::size_t error_size = 1024;

using Mp4Module = plugin::Module<qvid_api, ModuleError>;

// Never unloaded: libav* keeps process-wide state.
Mp4Module& mp4_module() {
    static Mp4Module module({"video", "MP4 module", "quartic_video_mp4.so", "QUARTIC_VIDEO_MODULE",
                             QUARTIC_VIDEO_BUILD_MODULE, QUARTIC_VIDEO_MISSING, QVID_FACTORY_SYMBOL,
                             QVID_ABI_VERSION});
    return module;
}

void check_range(const char* name, long value, long lo, long hi) {
    if (value < lo || value > hi)
        throw Error("video::Mp4Encoder: " + std::string(name) + " " + std::to_string(value) +
                    " is not in " + std::to_string(lo) + ".." + std::to_string(hi));
}

void check_even(const char* name, int value) {
    if (value % 2 != 0)
        throw Error("video::Mp4Encoder: " + std::string(name) + " " + std::to_string(value) +
                    " is odd; yuv420p needs even sizes (pad the frame by a pixel)");
}

// x264's presets (x264.h, x264_preset_names), checked here: x264 itself prints to stderr
// before libavcodec can route its log.
void check_preset(const std::string& preset) {
    static const char* const names[] = {"ultrafast", "superfast", "veryfast", "faster",
                                        "fast",      "medium",    "slow",     "slower",
                                        "veryslow",  "placebo"};
    for (const char* name : names)
        if (preset == name) return;
    throw Error("video::Mp4Encoder: unknown x264 preset \"" + preset +
                "\"; expected one of ultrafast, superfast, veryfast, faster, fast, medium, slow, "
                "slower, veryslow, placebo");
}

// A frame in yuv420p, the three planes one after another, rows `width` (Y) and
// width / 2 (U, V) bytes apart.
struct YuvFrame final : PreparedFrame {
    std::vector<std::uint8_t> planes;
};

}  // namespace

struct Mp4Encoder::Handle {
    qvid_params params{};
    std::string preset;  // params.preset points into it once open
    const qvid_api* api = nullptr;
    qvid_encoder* encoder = nullptr;  // null until open
    char error[error_size] = {};
    detail::FramePool<YuvFrame> pool;
    ~Handle() {
        if (encoder != nullptr) api->close(encoder);
    }

    void check(int code) {
        if (code != 0) throw Error(error[0] ? error : "video::Mp4Encoder: the module failed");
    }
};

Mp4Encoder::Mp4Encoder(int width, int height, int fps, const Mp4Options& options)
    : width_(width),
      height_(height),
      background_(options.background & 0xffffff),
      faststart_(options.faststart) {
    check_range("width", width, 2, 8192);
    check_range("height", height, 2, 8192);
    check_even("width", width);
    check_even("height", height);
    check_range("fps", fps, 1, 240);
    check_range("crf", options.crf, 0, 51);
    check_preset(options.preset);
    check_range("threads", options.threads, 1, 16);
    handle_ = std::make_unique<Handle>();
    handle_->params = {width, height, fps, options.crf, nullptr, options.threads};
    handle_->preset = options.preset;
}

void Mp4Encoder::open() {
    if (!handle_) throw Error("video::Mp4Encoder::open: the encoder has finished");
    if (handle_->encoder != nullptr) return;
    handle_->api = &mp4_module().table();
    handle_->params.preset = handle_->preset.c_str();
    handle_->check(
        handle_->api->open(&handle_->params, &handle_->encoder, handle_->error, error_size));
}

Mp4Encoder::~Mp4Encoder() = default;
Mp4Encoder::Mp4Encoder(Mp4Encoder&&) noexcept = default;
Mp4Encoder& Mp4Encoder::operator=(Mp4Encoder&&) noexcept = default;

std::unique_ptr<PreparedFrame> Mp4Encoder::prepare(const Frame& frame, int k) const {
    if (!handle_) throw Error("video::Mp4Encoder::prepare: the encoder has finished");
    check_frame("video::Mp4Encoder", frame, k, width_, height_);
    std::unique_ptr<YuvFrame> p = handle_->pool.take();
    p->k = k;
    const std::size_t luma = std::size_t(width_) * std::size_t(height_);
    p->planes.resize(luma + luma / 2);
    std::uint8_t* y = p->planes.data();
    detail::argb_to_yuv420(frame.argb, frame.stride, width_, height_, background_,
                           {y, y + luma, y + luma + luma / 4, width_, width_ / 2, width_ / 2});
    return p;
}

void Mp4Encoder::add(std::unique_ptr<PreparedFrame> prepared) {
    if (!handle_) throw Error("video::Mp4Encoder::add: the encoder has finished");
    open();
    std::unique_ptr<YuvFrame> frame =
        detail::take_prepared<YuvFrame>(std::move(prepared), frames_, "video::Mp4Encoder");
    const std::size_t luma = std::size_t(width_) * std::size_t(height_);
    const std::uint8_t* const planes[3] = {frame->planes.data(), frame->planes.data() + luma,
                                           frame->planes.data() + luma + luma / 4};
    const std::int32_t strides[3] = {width_, width_ / 2, width_ / 2};
    handle_->check(
        handle_->api->add(handle_->encoder, planes, strides, handle_->error, error_size));
    handle_->pool.give(std::move(frame));
    ++frames_;
}

std::string Mp4Encoder::finish() {
    if (!handle_) throw Error("video::Mp4Encoder::finish: the encoder has finished");
    if (frames_ == 0) throw Error("video::Mp4Encoder::finish: no frames were added");
    const std::uint8_t* data = nullptr;
    std::size_t size = 0;
    // The encoder is spent either way: libav* cannot resume after a failed trailer.
    const std::unique_ptr<Handle> handle = std::move(handle_);
    handle->check(handle->api->finish(handle->encoder, &data, &size, handle->error, error_size));
    std::string bytes(reinterpret_cast<const char*>(data), size);
    return faststart_ ? detail::faststart(bytes) : bytes;
}

std::string module_path() { return mp4_module().path(); }

}  // namespace quartic::video
