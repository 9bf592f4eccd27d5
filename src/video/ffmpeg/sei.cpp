// SPDX-License-Identifier: BSD-3-Clause
#include "video/ffmpeg/sei.hpp"

#include <algorithm>
#include <cstring>
#include <vector>

namespace quartic::video::ffmpeg {
namespace {

constexpr std::uint8_t x264_uuid[16] = {0xdc, 0x45, 0xe9, 0xbd, 0xe6, 0xd9, 0x48, 0xb7,
                                        0x96, 0x2c, 0xd8, 0x20, 0xd9, 0x23, 0xee, 0xef};

// nal[0] is the NAL header: type 6 (SEI), then payload type 5 (user data unregistered),
// a size of one or more bytes (0xff continues), and the UUID.
bool is_x264_sei(const std::uint8_t* nal, std::size_t size) {
    if (size < 3 || (nal[0] & 0x1f) != 6 || nal[1] != 5) return false;
    std::size_t i = 2;
    while (i < size && nal[i] == 0xff) ++i;
    ++i;  // the last size byte
    return i + 16 <= size && std::memcmp(nal + i, x264_uuid, 16) == 0;
}

// Start of the next 00 00 01 at or after from, or size.
std::size_t next_start_code(const std::uint8_t* d, std::size_t size, std::size_t from) {
    for (std::size_t i = from; i + 3 <= size; ++i)
        if (d[i] == 0 && d[i + 1] == 0 && d[i + 2] == 1) return i;
    return size;
}

}  // namespace

std::size_t drop_x264_version_sei(std::uint8_t* data, std::size_t size) {
    std::vector<std::uint8_t> kept;
    kept.reserve(size);
    const bool annex_b = size >= 3 && data[0] == 0 && data[1] == 0 &&
                         (data[2] == 1 || (size >= 4 && data[2] == 0 && data[3] == 1));
    if (annex_b) {
        // Units run from one start code (with its leading zero bytes) to the next.
        std::size_t begin = 0;
        while (begin < size) {
            const std::size_t code = next_start_code(data, size, begin);
            if (code == size) break;
            const std::size_t nal = code + 3;
            std::size_t end = next_start_code(data, size, nal);
            while (end < size && end > nal && data[end - 1] == 0) --end;  // 4-byte codes
            if (!is_x264_sei(data + nal, end - nal))
                kept.insert(kept.end(), data + begin, data + end);
            begin = end;
        }
    } else {
        for (std::size_t i = 0; i + 4 <= size;) {
            const std::size_t length = std::size_t(data[i]) << 24 | std::size_t(data[i + 1]) << 16 |
                                       std::size_t(data[i + 2]) << 8 | data[i + 3];
            const std::size_t end = std::min(size, i + 4 + length);
            if (!is_x264_sei(data + i + 4, end - i - 4))
                kept.insert(kept.end(), data + i, data + end);
            i = end;
        }
    }
    std::copy(kept.begin(), kept.end(), data);
    return kept.size();
}

}  // namespace quartic::video::ffmpeg
