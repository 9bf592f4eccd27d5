// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Test helpers: synthetic frames and clips, child processes, ffprobe, hashes.
#include "video/gif.hpp"
#include "video/mp4.hpp"

#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <vector>

#include "command.hpp"

namespace video_test {

using quartic::test::CommandResult;  // tests/support/command.hpp
using quartic::test::run_command;

// The next value of a linear congruential sequence (Numerical Recipes' constants), 24 bits.
inline std::uint32_t next_random(std::uint32_t& state) {
    state = state * 1664525u + 1013904223u;
    return state >> 8;
}

// Frame i of a moving pattern: ARGB32 opaque, a diagonal gradient sliding right and a
// square walking across, stride 4 * width.
inline std::vector<std::uint32_t> pattern_frame(int width, int height, int i) {
    std::vector<std::uint32_t> px(std::size_t(width) * height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const unsigned r = unsigned(x + 3 * i) * 255 / unsigned(width + 3 * i);
            const unsigned g = unsigned(y) * 255 / unsigned(height);
            px[std::size_t(y) * width + x] = 0xff000000u | r << 16 | g << 8 | 0x40;
        }
    const int side = height / 4, x0 = (5 * i) % (width - side), y0 = height / 3;
    for (int y = y0; y < y0 + side; ++y)
        for (int x = x0; x < x0 + side; ++x) px[std::size_t(y) * width + x] = 0xffffffffu;
    return px;
}

// The frame `pixels` holds, width x height with no padding.
inline quartic::video::Frame view(const std::vector<std::uint32_t>& pixels, int width, int height) {
    return {pixels.data(), width, height, 4 * std::ptrdiff_t(width)};
}

// The value of "key": N in ffprobe's JSON (first occurrence), or "" when absent.
inline std::string json_value(const std::string& json, const std::string& key) {
    const auto at = json.find("\"" + key + "\":");
    if (at == std::string::npos) return "";
    auto begin = json.find_first_not_of(" \"", at + key.size() + 3);
    auto end = json.find_first_of("\",\n}", begin);
    return json.substr(begin, end - begin);
}

// ffprobe's view of a file's first stream, decoding every frame.
inline std::string ffprobe(const std::string& file) {
    return run_command(
               "ffprobe -v error -count_frames -show_entries "
               "stream=nb_read_frames,width,height,codec_name,pix_fmt -of json '" +
               file + "'")
        .output;
}

// The clips the cross-process tests compare: 10 frames of 64x48.
inline std::string mp4_clip() {
    quartic::video::Mp4Encoder mp4(64, 48, 25);
    for (int i = 0; i < 10; ++i) mp4.add(view(pattern_frame(64, 48, i), 64, 48));
    return mp4.finish();
}

inline std::string gif_clip() {
    quartic::video::GifEncoder gif(64, 48, 25);
    for (int i = 0; i < 10; ++i) gif.add(view(pattern_frame(64, 48, i), 64, 48));
    return gif.finish();
}

// "SIZE HASH\n": the byte count and FNV-1a (64 bits) of bytes.
inline std::string hash_line(const std::string& bytes) {
    std::uint64_t h = 14695981039346656037ull;
    for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
    char text[64];
    std::snprintf(text, sizeof text, "%zu %016" PRIx64 "\n", bytes.size(), h);
    return text;
}

// The clip's frames through writer as a pipeline takes them: each prepared on one of
// `threads` threads at once, the last frames first, then added in order; the file.
inline std::string prepared_on_threads(quartic::video::AnimationWriter& writer,
                                       const std::vector<quartic::video::Frame>& frames,
                                       int threads) {
    const int n = int(frames.size());
    std::vector<std::unique_ptr<quartic::video::PreparedFrame>> prepared(frames.size());
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
        pool.emplace_back([&, t] {
            for (int k = n - 1 - t; k >= 0; k -= threads)
                prepared[std::size_t(k)] = writer.prepare(frames[std::size_t(k)], k);
        });
    for (std::thread& t : pool) t.join();
    for (auto& p : prepared) writer.add(std::move(p));
    return writer.finish();
}

}  // namespace video_test
