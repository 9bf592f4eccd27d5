// SPDX-License-Identifier: BSD-3-Clause
// Our giflib encoder, read back by giflib's decoder (DGifSlurp) and by ffprobe.
#include <catch2/catch.hpp>

#include <gif_lib.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "helpers.hpp"
#include "video/error.hpp"
#include "video/gif.hpp"

using namespace quartic::video;
using video_test::json_value;
using video_test::run_command;

namespace {

// Premultiplied ARGB32 of straight (r, g, b, a), as Cairo stores it.
constexpr std::uint32_t argb32(unsigned r, unsigned g, unsigned b, unsigned a = 255) {
    return (std::uint32_t(a) << 24) | (std::uint32_t(r * a / 255) << 16) |
           (std::uint32_t(g * a / 255) << 8) | std::uint32_t(b * a / 255);
}

// Pixels the test owns, handed to the encoder as a Frame.
struct Raster {
    int width, height;
    std::vector<std::uint32_t> pixels;
    Raster(int w, int h, std::uint32_t fill = 0)
        : width(w), height(h), pixels(std::size_t(w) * h, fill) {}
    std::uint32_t& at(int x, int y) { return pixels[std::size_t(y) * width + x]; }
    std::uint32_t at(int x, int y) const { return pixels[std::size_t(y) * width + x]; }
    operator Frame() const { return {pixels.data(), width, height, 4 * std::ptrdiff_t(width)}; }
};

// All frames through one encoder at fps frames a second.
std::string encode_gif(const std::vector<Raster>& frames, int fps, int loop_count = 0) {
    GifOptions options;
    options.loop_count = loop_count;
    GifEncoder encoder(frames.front().width, frames.front().height, fps, options);
    for (const Raster& frame : frames) encoder.add(frame);
    return encoder.finish();
}

// A moving scene: a horizontal gradient, a flat band, a square walking right; opaque.
Raster scene(int width, int height, int i) {
    Raster r(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            r.at(x, y) = argb32((x + 4 * i) * 255 / (width + 4 * i), y * 255 / height, 90);
    for (int y = height - 8; y < height; ++y)
        for (int x = 0; x < width; ++x) r.at(x, y) = argb32(0x1f, 0x77, 0xb4);  // #1f77b4
    for (int y = 10; y < 20; ++y)
        for (int x = 3 * i; x < 3 * i + 10; ++x) r.at(x, y) = argb32(255, 255, 255);
    return r;
}

std::vector<Raster> clip(int frames, int width = 80, int height = 60) {
    std::vector<Raster> out;
    for (int i = 0; i < frames; ++i) out.push_back(scene(width, height, i));
    return out;
}

// A GIF decoded by giflib from memory, every frame composited onto the canvas as a
// browser does (disposal "do not dispose"): canvases[i] is 0x00RRGGBB after frame i.
struct DecodedGif {
    GifFileType* gif = nullptr;
    std::vector<std::vector<std::uint32_t>> canvases;
    std::vector<int> delays;

    explicit DecodedGif(const std::string& bytes) : data(bytes) {
        int error = 0;
        gif = DGifOpen(this, read, &error);
        REQUIRE(gif != nullptr);
        REQUIRE(DGifSlurp(gif) == GIF_OK);
        std::vector<std::uint32_t> canvas(std::size_t(gif->SWidth) * gif->SHeight, 0);
        for (int i = 0; i < gif->ImageCount; ++i) {
            const SavedImage& image = gif->SavedImages[i];
            const GifImageDesc& d = image.ImageDesc;
            const ColorMapObject* map = d.ColorMap ? d.ColorMap : gif->SColorMap;
            REQUIRE(map != nullptr);
            for (int y = 0; y < d.Height; ++y)
                for (int x = 0; x < d.Width; ++x) {
                    const GifColorType c = map->Colors[image.RasterBits[y * d.Width + x]];
                    canvas[std::size_t(d.Top + y) * gif->SWidth + d.Left + x] =
                        std::uint32_t(c.Red) << 16 | std::uint32_t(c.Green) << 8 | c.Blue;
                }
            canvases.push_back(canvas);
            GraphicsControlBlock gcb{};
            REQUIRE(DGifSavedExtensionToGCB(gif, i, &gcb) == GIF_OK);
            delays.push_back(gcb.DelayTime);
        }
    }
    ~DecodedGif() { DGifCloseFile(gif, nullptr); }
    DecodedGif(const DecodedGif&) = delete;
    DecodedGif& operator=(const DecodedGif&) = delete;

private:
    std::string data;
    std::size_t position = 0;

    static int read(GifFileType* gif, GifByteType* out, int length) {
        auto* self = static_cast<DecodedGif*>(gif->UserData);
        const std::size_t n = std::min(std::size_t(length), self->data.size() - self->position);
        std::memcpy(out, self->data.data() + self->position, n);
        self->position += n;
        return int(n);
    }
};

int channel_error(std::uint32_t a, std::uint32_t b) {
    int worst = 0;
    for (int shift : {16, 8, 0})
        worst = std::max(worst, std::abs(int((a >> shift) & 0xff) - int((b >> shift) & 0xff)));
    return worst;
}

}  // namespace

TEST_CASE("GifEncoder: giflib reads back the frames, delays and loop", "[gif]") {
    const std::vector<Raster> frames = clip(12);
    const std::string bytes = encode_gif(frames, 25, 0);
    CHECK(bytes.substr(0, 6) == "GIF89a");
    // The Netscape extension: "NETSCAPE2.0", sub-block of 3: 1, loop count 0 (forever).
    CHECK(bytes.find(std::string("NETSCAPE2.0\x03\x01\x00\x00", 15)) != std::string::npos);
    const DecodedGif gif(bytes);
    CHECK(gif.gif->SWidth == 80);
    CHECK(gif.gif->SHeight == 60);
    REQUIRE(gif.gif->ImageCount == 12);
    CHECK(gif.delays == std::vector<int>(12, 4));
    for (int i = 0; i < 12; ++i) {
        const Raster& source = frames[std::size_t(i)];
        int worst = 0;
        double sum = 0;
        for (int y = 0; y < source.height; ++y)
            for (int x = 0; x < source.width; ++x) {
                const int e = channel_error(gif.canvases[i][std::size_t(y) * 80 + x],
                                            source.at(x, y) & 0xffffff);
                worst = std::max(worst, e);
                sum += e;
            }
        INFO("frame " << i);
        // A two-way gradient of ~4800 colours in 256. Measured: worst 11-12 levels (the
        // largest channel error of a pixel); mean 5.3 on the gradient alone.
        CHECK(worst <= 14);
        CHECK(sum / (80 * 60) <= 6);
        // Flat colours come back exact: the band and the square.
        CHECK(gif.canvases[i][std::size_t(55) * 80 + 40] == 0x1f77b4);
        CHECK(gif.canvases[i][std::size_t(15) * 80 + 3 * i + 5] == 0xffffff);
    }
}

TEST_CASE("GifEncoder: delays keep the clip's length at any frame rate", "[gif]") {
    // Each frame ends at its exact time, 100 k / fps cs, rounded: 30 fps alternates 3 and
    // 4 cs (3, 4, 3 for every 10 cs), so 90 frames last 3 s, not 2.7 s at 3 cs each.
    for (int fps : {30, 25, 24, 7, 50, 60}) {
        GifEncoder enc(8, 8, fps);
        for (int i = 0; i < 90; ++i) enc.add(Raster(8, 8, argb32(i, 0, 0)));
        const DecodedGif gif(enc.finish());
        REQUIRE(gif.delays.size() == 90);
        INFO(fps << " fps");
        int elapsed = 0;
        for (std::size_t k = 0; k < gif.delays.size(); ++k) {
            elapsed += gif.delays[k];
            // Browsers play delays under 2 cs as 10 cs: above 50 fps each frame is 2 cs.
            const double exact = fps > 50 ? 2.0 * (k + 1) : 100.0 * (k + 1) / fps;
            REQUIRE(std::abs(elapsed - exact) <= 0.5);
            REQUIRE(gif.delays[k] >= 2);
        }
    }
    const std::vector<int> expected = {3, 4, 3, 3, 4, 3};
    GifEncoder thirty(8, 8, 30);
    for (int i = 0; i < 6; ++i) thirty.add(Raster(8, 8, argb32(0, i, 0)));
    CHECK(DecodedGif(thirty.finish()).delays == expected);
}

TEST_CASE("GifEncoder: ffprobe plays 120 frames at 30 fps in 4 s", "[gif]") {
    const std::string file = (std::filesystem::temp_directory_path() /
                              ("gif-length-" + std::to_string(::getpid()) + ".gif"))
                                 .string();
    std::vector<Raster> frames;
    for (int i = 0; i < 120; ++i) frames.emplace_back(16, 12, argb32(2 * i, 0, 255 - 2 * i));
    std::ofstream(file, std::ios::binary) << encode_gif(frames, 30);
    const auto r =
        run_command("ffprobe -v error -show_entries format=duration -of csv=p=0 '" + file + "'");
    std::filesystem::remove(file);
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    CHECK(std::stod(r.output) == Approx(4.0).margin(1e-9));
}

TEST_CASE("GifEncoder: only the changed rectangle is stored", "[gif]") {
    Raster a(64, 32, argb32(10, 20, 30)), b = a, c = a;
    for (int y = 5; y < 9; ++y)
        for (int x = 40; x < 50; ++x) b.at(x, y) = argb32(200, 0, 0);
    GifEncoder enc(64, 32, 10);  // 10 frames a second
    enc.add(a);
    enc.add(b);
    enc.add(b);  // unchanged: a one-pixel frame
    enc.add(c);
    CHECK(enc.frame_count() == 4);
    const DecodedGif gif(enc.finish());
    REQUIRE(gif.gif->ImageCount == 4);
    auto rect = [&](int i) {
        const GifImageDesc& d = gif.gif->SavedImages[i].ImageDesc;
        return std::vector<int>{d.Left, d.Top, d.Width, d.Height};
    };
    CHECK(rect(0) == std::vector<int>{0, 0, 64, 32});
    CHECK(rect(1) == std::vector<int>{40, 5, 10, 4});
    CHECK(rect(2) == std::vector<int>{0, 0, 1, 1});
    CHECK(rect(3) == std::vector<int>{40, 5, 10, 4});
    for (int i = 0; i < 4; ++i) {
        const Raster& source = i == 0 || i == 3 ? a : b;
        for (int y = 0; y < 32; ++y)
            for (int x = 0; x < 64; ++x)
                REQUIRE(gif.canvases[i][std::size_t(y) * 64 + x] == (source.at(x, y) & 0xffffff));
    }
}

TEST_CASE("GifEncoder: translucent pixels are composited onto the background", "[gif]") {
    Raster r(4, 2, argb32(0, 0, 0, 0));
    r.at(1, 0) = argb32(200, 100, 0, 128);  // premultiplied (100, 50, 0)
    GifOptions options;
    options.background = argb32(0, 0, 255);
    options.loop_count = -1;
    GifEncoder enc(4, 2, 20, options);
    enc.add(r);
    const std::string bytes = enc.finish();
    CHECK(bytes.find("NETSCAPE2.0") == std::string::npos);  // plays once
    const DecodedGif gif(bytes);
    CHECK(gif.canvases[0][0] == 0x0000ff);
    // 100 + 0, 50 + 0, 0 + 255 · 127 / 255.
    CHECK(channel_error(gif.canvases[0][1], 0x64327f) <= 1);
}

TEST_CASE("GifEncoder: the same frames give the same bytes", "[gif]") {
    const std::vector<Raster> frames = clip(6);
    const std::string first = encode_gif(frames, 30, 2);
    CHECK(encode_gif(frames, 30, 2) == first);
    CHECK(encode_gif(frames, 25, 2) != first);
}

TEST_CASE("GifEncoder: frames prepared on several threads at once give the bytes of add", "[gif]") {
    const std::vector<Raster> frames = clip(9);
    std::vector<Frame> views;
    for (const Raster& r : frames) views.push_back(r);
    const std::string serial = encode_gif(frames, 30);
    for (int threads : {1, 2, 4}) {
        INFO(threads << " threads");
        GifEncoder gif(80, 60, 30);
        CHECK(video_test::prepared_on_threads(gif, views, threads) == serial);
    }
}

TEST_CASE("GifEncoder: add takes frames in order, as this encoder prepared them", "[gif]") {
    using Catch::Matchers::Contains;
    const std::vector<Raster> frames = clip(2);
    GifEncoder gif(80, 60, 30), other(80, 60, 30);
    auto second = gif.prepare(frames[1], 1);
    CHECK_THROWS_WITH(gif.add(std::move(second)),
                      Contains("video::GifEncoder::add: expected frame 0"));
    CHECK_THROWS_WITH(gif.add(other.prepare(frames[0], 1)), Contains("expected frame 0"));
    CHECK_THROWS_WITH(gif.add(nullptr), Contains("expected frame 0"));
    gif.add(gif.prepare(frames[0], 0));
    CHECK(gif.frame_count() == 1);
    CHECK_THROWS_WITH(gif.prepare(Raster(81, 60), 1),
                      Contains("video::GifEncoder::add: frame 1 is 81x60"));
}

TEST_CASE("GifEncoder: ffprobe decodes the frames and size", "[gif]") {
    const std::string file = (std::filesystem::temp_directory_path() /
                              ("gif-test-" + std::to_string(::getpid()) + ".gif"))
                                 .string();
    std::ofstream(file, std::ios::binary) << encode_gif(clip(9), 25);
    const std::string json = video_test::ffprobe(file);
    std::filesystem::remove(file);
    INFO(json);
    CHECK(json_value(json, "codec_name") == "gif");
    CHECK(json_value(json, "width") == "80");
    CHECK(json_value(json, "height") == "60");
    CHECK(json_value(json, "nb_read_frames") == "9");
}

TEST_CASE("GifEncoder: bad input is refused with a clear message", "[gif]") {
    using Catch::Matchers::Contains;
    std::vector<Raster> mixed = clip(2);
    mixed.push_back(Raster(81, 60));
    CHECK_THROWS_WITH(encode_gif(mixed, 25),
                      Contains("video::GifEncoder::add: frame 2 is 81x60, expected 80x60"));
    CHECK_THROWS_WITH(GifEncoder(0, 10, 25), Contains("width 0 is not in 1..65535"));
    CHECK_THROWS_WITH(GifEncoder(10, 70000, 25), Contains("height 70000 is not in 1..65535"));
    CHECK_THROWS_WITH(GifEncoder(10, 10, 0), Contains("fps 0 is not in 1..240"));
    CHECK_THROWS_WITH(GifEncoder(10, 10, 25, {-2}), Contains("loop count -2"));
    GifEncoder empty(10, 10, 25);
    CHECK_THROWS_WITH(empty.finish(), Contains("no frames were added"));
    GifEncoder done(10, 10, 25);
    done.add(Raster(10, 10));
    done.finish();
    CHECK_THROWS_WITH(done.add(Raster(10, 10)), Contains("has finished"));
    const Raster frame(10, 10);
    GifEncoder enc(10, 10, 25);
    CHECK_THROWS_WITH(enc.add({nullptr, 10, 10, 40}), Contains("frame 0: null pixels"));
    CHECK_THROWS_WITH(enc.add({frame.pixels.data(), 10, 10, 36}), Contains("stride 36 bytes"));
}
