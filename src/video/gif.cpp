// SPDX-License-Identifier: BSD-3-Clause
#include "video/gif.hpp"

#include <gif_lib.h>

#include <algorithm>
#include <utility>

#include <fmt/format.h>

#include "video/detail/frame_pool.hpp"
#include "video/detail/gif_frame.hpp"
#include "video/detail/gif_lzw.hpp"
#include "video/detail/gif_palette.hpp"
#include "video/error.hpp"

namespace quartic::video {
namespace {

// giflib's output callback: append to the std::string in UserData.
int append(GifFileType* gif, const GifByteType* data, int length) {
    static_cast<std::string*>(gif->UserData)->append(reinterpret_cast<const char*>(data), length);
    return length;
}

[[noreturn]] void fail(const char* what, int code) {
    throw Error(fmt::format("video::GifEncoder: {} failed: {}", what,
                            GifErrorString(code) ? GifErrorString(code) : "unknown giflib error"));
}

void check_range(const char* name, int value, int lo, int hi) {
    if (value < lo || value > hi)
        throw Error(fmt::format("video::GifEncoder: {} {} is not in {}..{}", name, value, lo, hi));
}

// A giflib colour map of the palette, padded to a power of two (GifMakeMapObject
// accepts nothing else; giflib's quantizer returns any count).
struct ColorMap {
    ColorMapObject* map;
    explicit ColorMap(const std::vector<std::uint32_t>& palette) {
        int size = 2;
        while (size < int(palette.size())) size *= 2;
        std::vector<GifColorType> colors(std::size_t(size), GifColorType{0, 0, 0});
        for (std::size_t i = 0; i < palette.size(); ++i)
            colors[i] = {GifByteType(palette[i] >> 16), GifByteType(palette[i] >> 8),
                         GifByteType(palette[i])};
        map = GifMakeMapObject(size, colors.data());
        if (map == nullptr) throw Error("video::GifEncoder: out of memory for a colour map");
    }
    ~ColorMap() { GifFreeMapObject(map); }
    ColorMap(const ColorMap&) = delete;
    ColorMap& operator=(const ColorMap&) = delete;
};

// A frame composited onto the background, and indexed through a palette made of the whole
// frame: what depends on the frame alone (the rectangle stored depends on the frame before).
struct GifFrame final : PreparedFrame {
    std::vector<std::uint32_t> rgb;  // opaque 0x00RRGGBB
    detail::FramePalette palette;
    detail::IndexedImage indexed;  // the whole frame
};

}  // namespace

int gif_delay(int k, int fps) {
    if (fps > 50) return 2;
    // round(100 k / fps) cs, halves up, in integers: exact for every k.
    auto elapsed = [fps](long long frames) { return (200 * frames + fps) / (2LL * fps); };
    return int(elapsed(k + 1) - elapsed(k));
}

struct GifEncoder::State {
    int width, height, fps;
    GifOptions options;
    std::string out;
    GifFileType* gif = nullptr;
    int frames = 0;
    std::unique_ptr<GifFrame> previous;  // the frame last added
    detail::IndexedImage image;          // the rectangle stored, its buffers reused
    detail::GifLzw lzw;
    std::string blocks;  // the rectangle's image data
    detail::FramePool<GifFrame> pool;

    ~State() {
        if (gif != nullptr) EGifCloseFile(gif, nullptr);  // frees it whatever happens
    }

    void open() {
        int code = 0;
        gif = EGifOpen(&out, append, &code);
        if (gif == nullptr) fail("EGifOpen", code);
        EGifSetGifVersion(gif, true);  // GIF89a: needed for delays and the loop extension
        // No global colour map: every frame carries its own. Colour resolution 8 bits.
        if (EGifPutScreenDesc(gif, width, height, 8, 0, nullptr) == GIF_ERROR)
            fail("EGifPutScreenDesc", gif->Error);
        if (options.loop_count >= 0) put_loop();
    }

    // The Netscape 2.0 application extension: sub-block 1, loop count little-endian.
    void put_loop() {
        const GifByteType count[3] = {1, GifByteType(options.loop_count & 0xff),
                                      GifByteType(options.loop_count >> 8)};
        if (EGifPutExtensionLeader(gif, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
            EGifPutExtensionBlock(gif, 11, "NETSCAPE2.0") == GIF_ERROR ||
            EGifPutExtensionBlock(gif, 3, count) == GIF_ERROR ||
            EGifPutExtensionTrailer(gif) == GIF_ERROR)
            fail("writing the loop extension", gif->Error);
    }

    void put(const detail::IndexedImage& image, detail::PixelRect rect) {
        GraphicsControlBlock gcb{};
        gcb.DisposalMode = DISPOSE_DO_NOT;  // later frames draw over this one
        gcb.UserInputFlag = false;
        gcb.DelayTime = gif_delay(frames, fps);
        gcb.TransparentColor = NO_TRANSPARENT_COLOR;
        GifByteType ext[4];
        const std::size_t length = EGifGCBToExtension(&gcb, ext);
        if (EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, int(length), ext) == GIF_ERROR)
            fail("writing a graphics control block", gif->Error);
        const ColorMap map(image.palette);
        if (EGifPutImageDesc(gif, rect.x, rect.y, rect.width, rect.height, false, map.map) ==
            GIF_ERROR)
            fail("EGifPutImageDesc", gif->Error);
        // giflib's own coding would be EGifPutLine: the same codes (detail/gif_lzw.hpp).
        blocks.clear();
        lzw.encode(image.indices.data(), image.indices.size(), std::max(2, map.map->BitsPerPixel),
                   blocks);
        put_data(blocks);
    }

    // The image's data sub-blocks, then the empty one. giflib wrote the minimum code size
    // with the image descriptor.
    void put_data(const std::string& data) {
        const auto* at = reinterpret_cast<const GifByteType*>(data.data());
        const auto* stop = at + data.size();
        if (EGifPutCode(gif, 0, at) == GIF_ERROR) fail("EGifPutCode", gif->Error);
        for (at += at[0] + 1; at < stop; at += at[0] + 1)
            if (EGifPutCodeNext(gif, at) == GIF_ERROR) fail("EGifPutCodeNext", gif->Error);
        if (EGifPutCodeNext(gif, nullptr) == GIF_ERROR) fail("EGifPutCodeNext", gif->Error);
    }
};

GifEncoder::GifEncoder(int width, int height, int fps, const GifOptions& options) {
    check_range("width", width, 1, 65535);
    check_range("height", height, 1, 65535);
    check_range("fps", fps, 1, 240);
    check_range("loop count", options.loop_count, -1, 65535);
    state_ = std::make_unique<State>();
    state_->width = width;
    state_->height = height;
    state_->fps = fps;
    state_->options = options;
    state_->open();
}

GifEncoder::~GifEncoder() = default;
GifEncoder::GifEncoder(GifEncoder&&) noexcept = default;
GifEncoder& GifEncoder::operator=(GifEncoder&&) noexcept = default;

int GifEncoder::frame_count() const { return state_ ? state_->frames : 0; }

std::unique_ptr<PreparedFrame> GifEncoder::prepare(const Frame& frame, int k) const {
    if (!state_) throw Error("video::GifEncoder::prepare: the encoder has finished");
    const State& s = *state_;
    check_frame("video::GifEncoder", frame, k, s.width, s.height);
    std::unique_ptr<GifFrame> p = s.pool.take();
    p->k = k;
    detail::composite_opaque(frame, s.options.background, p->rgb);
    const detail::PixelRect whole{0, 0, s.width, s.height};
    detail::make_palette(p->rgb, s.width, whole, p->palette);
    detail::index_pixels(p->palette, p->rgb, s.width, whole, p->indexed);
    return p;
}

void GifEncoder::add(std::unique_ptr<PreparedFrame> prepared) {
    if (!state_) throw Error("video::GifEncoder::add: the encoder has finished");
    State& s = *state_;
    std::unique_ptr<GifFrame> frame =
        detail::take_prepared<GifFrame>(std::move(prepared), s.frames, "video::GifEncoder");
    detail::PixelRect rect{0, 0, s.width, s.height};
    if (s.options.crop_unchanged && s.frames > 0) {
        rect = detail::changed_rect(s.previous->rgb, frame->rgb, s.width, s.height);
        if (rect.empty()) rect = {0, 0, 1, 1};  // a GIF frame holds at least one pixel
    }
    detail::crop(frame->indexed, s.width, rect, s.image);
    s.put(s.image, rect);
    if (s.previous) s.pool.give(std::move(s.previous));
    s.previous = std::move(frame);
    ++s.frames;
}

std::string GifEncoder::finish() {
    if (!state_) throw Error("video::GifEncoder::finish: the encoder has finished");
    if (state_->frames == 0) throw Error("video::GifEncoder::finish: no frames were added");
    int code = 0;
    GifFileType* gif = std::exchange(state_->gif, nullptr);
    if (EGifCloseFile(gif, &code) == GIF_ERROR) fail("EGifCloseFile", code);
    std::string out = std::move(state_->out);
    state_.reset();
    return out;
}

}  // namespace quartic::video
