// SPDX-License-Identifier: BSD-3-Clause
// The MP4 writer, read back by an independent decoder (ffprobe/ffmpeg from Debian's ffmpeg).
#include "helpers.hpp"

#include "video/error.hpp"
#include "video/mp4.hpp"

#include <catch2/catch.hpp>

#include <cinttypes>
#include <cstdio>
#include <algorithm>
#include <filesystem>
#include <fstream>

#include <unistd.h>

using namespace quartic::video;
using video_test::json_value;
using video_test::run_command;
using video_test::view;

namespace {

// A file under the system temp dir, removed at scope exit.
struct TempFile {
    std::string path;
    explicit TempFile(const std::string& name)
        : path((std::filesystem::temp_directory_path() /
                ("video-test-" + std::to_string(::getpid()) + "-" + name))
                   .string()) {}
    ~TempFile() { std::filesystem::remove(path); }
    void write(const std::string& bytes) const { std::ofstream(path, std::ios::binary) << bytes; }
};

std::string encode(int width, int height, int frames, const Mp4Options& options = {}) {
    Mp4Encoder mp4(width, height, 25, options);
    for (int i = 0; i < frames; ++i)
        mp4.add(view(video_test::pattern_frame(width, height, i), width, height));
    return mp4.finish();
}

}  // namespace

TEST_CASE("ffprobe reads the frames, size and format written", "[video][mp4]") {
    TempFile file("probe.mp4");
    file.write(encode(320, 240, 30));
    const std::string json = video_test::ffprobe(file.path);
    INFO(json);
    CHECK(json_value(json, "codec_name") == "h264");
    CHECK(json_value(json, "pix_fmt") == "yuv420p");
    CHECK(json_value(json, "width") == "320");
    CHECK(json_value(json, "height") == "240");
    CHECK(json_value(json, "nb_read_frames") == "30");
}

TEST_CASE("a decoded frame keeps its colours", "[video][mp4]") {
    // A flat frame of (200, 60, 30), a translucent one over the white background.
    constexpr int w = 64, h = 48;
    Mp4Options options;
    options.crf = 18;
    options.background = 0xffffff;
    Mp4Encoder mp4(w, h, 25, options);
    std::vector<std::uint32_t> flat(w * h, 0xffc83c1eu);
    std::vector<std::uint32_t> half(w * h, 0x80000000u);  // black at alpha 128: grey 127
    mp4.add(view(flat, w, h));
    mp4.add(view(half, w, h));
    TempFile file("colour.mp4");
    file.write(mp4.finish());
    TempFile raw("colour.rgb");
    auto r = run_command("ffmpeg -v error -y -i '" + file.path + "' -f rawvideo -pix_fmt rgb24 '" +
                         raw.path + "'");
    REQUIRE(r.exit_code == 0);
    std::ifstream in(raw.path, std::ios::binary);
    std::string rgb((std::istreambuf_iterator<char>(in)), {});
    REQUIRE(rgb.size() == std::size_t(2 * w * h * 3));
    auto at = [&](int frame, int c) { return int(std::uint8_t(rgb[frame * w * h * 3 + c])); };
    const std::size_t centre = (h / 2 * w + w / 2) * 3;
    // Measured: within 2 of the source (BT.709 both ways, 8-bit rounding, CRF 18).
    CHECK(std::abs(at(0, centre + 0) - 200) <= 4);
    CHECK(std::abs(at(0, centre + 1) - 60) <= 4);
    CHECK(std::abs(at(0, centre + 2) - 30) <= 4);
    for (int c = 0; c < 3; ++c) CHECK(std::abs(at(1, centre + c) - 127) <= 4);
}

TEST_CASE("the same frames give the same bytes in one process", "[video][mp4]") {
    const std::string first = encode(64, 48, 10);
    CHECK(encode(320, 240, 5) != first);  // another clip in between, other sizes
    CHECK(encode(64, 48, 10) == first);
    CHECK(first.find("Lavf") == std::string::npos);  // no muxer version tag (bitexact)
    CHECK(first.find("x264") == std::string::npos);  // nor x264's version SEI (sei.hpp)
}

TEST_CASE("frames prepared on several threads at once give the bytes of add", "[video][mp4]") {
    std::vector<std::vector<std::uint32_t>> pixels;
    std::vector<Frame> frames;
    for (int i = 0; i < 12; ++i) pixels.push_back(video_test::pattern_frame(64, 48, i));
    for (const auto& p : pixels) frames.push_back(view(p, 64, 48));
    const std::string serial = encode(64, 48, 12);
    for (int threads : {1, 3}) {
        INFO(threads << " threads");
        Mp4Encoder mp4(64, 48, 25);
        CHECK(video_test::prepared_on_threads(mp4, frames, threads) == serial);
    }
}

TEST_CASE("add takes frames in order, as this encoder prepared them", "[video][mp4]") {
    using Catch::Matchers::Contains;
    const std::vector<std::uint32_t> pixels = video_test::pattern_frame(64, 48, 0);
    Mp4Encoder mp4(64, 48, 25);
    GifEncoder gif(64, 48, 25);
    CHECK_THROWS_WITH(mp4.add(mp4.prepare(view(pixels, 64, 48), 1)),
                      Contains("video::Mp4Encoder::add: expected frame 0"));
    CHECK_THROWS_WITH(mp4.add(gif.prepare(view(pixels, 64, 48), 0)), Contains("expected frame 0"));
    mp4.add(mp4.prepare(view(pixels, 64, 48), 0));
    CHECK(mp4.frame_count() == 1);
}

TEST_CASE("faststart puts the index first and changes no frame", "[video][mp4]") {
    Mp4Options late;
    late.faststart = false;
    const std::string first = encode(320, 240, 12), last = encode(320, 240, 12, late);
    CHECK(first.size() == last.size());
    CHECK(first.find("moov") < first.find("mdat"));
    CHECK(last.find("moov") > last.find("mdat"));
    TempFile a("first.mp4"), b("last.mp4");
    a.write(first);
    b.write(last);
    // Every decoded frame's MD5, which needs the moved chunk offsets to be right.
    auto frames = [](const std::string& file) {
        return run_command("ffmpeg -v error -i '" + file + "' -f framemd5 -").output;
    };
    const std::string md5 = frames(a.path);
    INFO(md5);
    CHECK(std::count(md5.begin(), md5.end(), '\n') >= 12);
    CHECK(md5 == frames(b.path));
    CHECK(json_value(video_test::ffprobe(a.path), "nb_read_frames") == "12");
}

TEST_CASE("bad input is refused with a clear message", "[video][mp4]") {
    using Catch::Matchers::Contains;
    CHECK_THROWS_WITH(Mp4Encoder(321, 240, 25), Contains("width 321 is odd"));
    CHECK_THROWS_WITH(Mp4Encoder(320, 239, 25), Contains("height 239 is odd"));
    CHECK_THROWS_WITH(Mp4Encoder(0, 240, 25), Contains("width 0 is not in 2..8192"));
    CHECK_THROWS_WITH(Mp4Encoder(320, 240, 0), Contains("fps 0 is not in 1..240"));
    CHECK_THROWS_WITH(Mp4Encoder(320, 240, 25, {52}), Contains("crf 52 is not in 0..51"));
    CHECK_THROWS_WITH(Mp4Encoder(320, 240, 25, {20, "warp-speed"}),
                      Contains("unknown x264 preset \"warp-speed\""));
    CHECK_THROWS_WITH(Mp4Encoder(320, 240, 25, {20, "veryfast", 0}),
                      Contains("threads 0 is not in 1..16"));
    Mp4Encoder empty(64, 48, 25);
    CHECK_THROWS_WITH(empty.finish(), Contains("no frames"));
    Mp4Encoder mp4(64, 48, 25);
    const auto frame = video_test::pattern_frame(64, 48, 0);
    CHECK_THROWS_WITH(mp4.add({frame.data(), 64, 48, 4 * 63}), Contains("stride 252 bytes"));
    CHECK_THROWS_WITH(mp4.add(view(frame, 62, 48)), Contains("frame 0 is 62x48, expected 64x48"));
    CHECK_THROWS_WITH(mp4.add({nullptr, 64, 48, 4 * 64}), Contains("null pixels"));
    mp4.add(view(frame, 64, 48));
    CHECK(mp4.frame_count() == 1);
    CHECK_FALSE(mp4.finish().empty());
    CHECK_THROWS_WITH(mp4.add(view(frame, 64, 48)), Contains("has finished"));
    CHECK_THROWS_AS(mp4.finish(), Error);
}

TEST_CASE("a padded stride is honoured", "[video][mp4]") {
    constexpr int w = 64, h = 48, pad = 16;
    Mp4Encoder tight(w, h, 25), padded(w, h, 25);
    for (int i = 0; i < 3; ++i) {
        const auto frame = video_test::pattern_frame(w, h, i);
        std::vector<std::uint32_t> wide(std::size_t(w + pad) * h, 0xff00ff00u);
        for (int y = 0; y < h; ++y)
            std::copy_n(&frame[std::size_t(y) * w], w, &wide[std::size_t(y) * (w + pad)]);
        tight.add(view(frame, w, h));
        padded.add({wide.data(), w, h, 4 * (w + pad)});
    }
    CHECK(tight.finish() == padded.finish());
}
