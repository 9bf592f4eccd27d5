// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The LZW coding of a GIF image's pixels (GIF89a, section 22 and appendix F). giflib 5.2
// looks each pixel up in a hash table whose keys cluster, through a call a pixel: 8% of
// the attitude-flip clip's CPU went there (docs/design.md §4). This coder emits the codes
// giflib does, so the GIF's bytes stay the same, from a table that keeps its probes short.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace quartic::video::detail {

class GifLzw {
public:
    // The image data of count >= 1 pixels (each masked to bits_per_pixel, 2..8, as giflib
    // does): sub-blocks of at most 255 bytes, each after its length byte, appended to out,
    // without the minimum code size before them and the empty block after them. As
    // giflib's: a clear code first; the code width grows once the next free code needs it,
    // checked after each code is written; a clear code, not a new entry, once 4095 codes
    // are taken; then the last prefix and end of information, and the bits padded to a byte.
    void encode(const std::uint8_t* pixels, std::size_t count, int bits_per_pixel,
                std::string& out);

private:
    // Where the string of `code` is one pixel value repeated: then the match goes on
    // through a run of it without a lookup a pixel (plots are mostly flat colour).
    struct Run {
        std::uint8_t pixel = 0;
        std::uint16_t length = 0;  // 0: not a run
    };
    void restart_tables(std::uint32_t clear);
    // From pixel i on, the longest string that begins as the run code `prefix` and goes
    // on with its pixel value, as far as the run's codes reach; returns the next pixel.
    std::size_t follow_run(const std::uint8_t* pixels, std::size_t i, std::size_t count,
                           std::uint8_t mask, std::uint32_t& prefix) const;
    // The table's slot of the string prefix + pixel (key = prefix << 8 | pixel), or the
    // empty slot where add() makes it a code.
    std::uint32_t slot_for(std::uint32_t key) const;
    void add(std::uint32_t slot, std::uint32_t key, std::uint32_t code);

    std::vector<std::uint32_t> table_;  // (prefix << 8 | pixel) << 12 | code, or empty
    std::vector<Run> runs_;             // a code's run, if it is one
    // The codes of pixel value v repeated 1, 2, ... times: every length up to the longest
    // is a code, each being the one before it with one more v.
    std::vector<std::vector<std::uint16_t>> run_codes_;
    std::vector<std::uint8_t> bytes_;  // the packed codes before they are cut into blocks
};

}  // namespace quartic::video::detail
