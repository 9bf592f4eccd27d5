// SPDX-License-Identifier: BSD-3-Clause
#include "video/detail/faststart.hpp"

#include <cstdint>
#include <cstring>
#include <optional>
#include <vector>

namespace quartic::video::detail {
namespace {

std::uint64_t read_be(const std::uint8_t* p, int bytes) {
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v = v << 8 | p[i];
    return v;
}

void write_be(std::uint8_t* p, int bytes, std::uint64_t v) {
    for (int i = bytes - 1; i >= 0; --i, v >>= 8) p[i] = std::uint8_t(v);
}

struct Box {
    std::size_t offset, size, header;  // header: 8, or 16 with a 64-bit size
    char type[5];
};

// The boxes of [begin, end) of data, or nothing when they do not tile it exactly.
std::optional<std::vector<Box>> boxes(const std::uint8_t* data, std::size_t begin,
                                      std::size_t end) {
    std::vector<Box> out;
    for (std::size_t at = begin; at < end;) {
        if (end - at < 8) return std::nullopt;
        Box box{at, std::size_t(read_be(data + at, 4)), 8, {}};
        std::memcpy(box.type, data + at + 4, 4);
        if (box.size == 1) {  // 64-bit size after the type
            if (end - at < 16) return std::nullopt;
            box.size = std::size_t(read_be(data + at + 8, 8));
            box.header = 16;
        } else if (box.size == 0) {
            box.size = end - at;  // to the end
        }
        if (box.size < box.header || box.size > end - at) return std::nullopt;
        out.push_back(box);
        at += box.size;
    }
    return out;
}

bool is(const Box& box, const char* type) { return std::memcmp(box.type, type, 4) == 0; }

// Adds delta to every chunk offset under the box list of [begin, end); false on overflow
// or a malformed table.
bool shift_offsets(std::uint8_t* data, std::size_t begin, std::size_t end, std::uint64_t delta) {
    const auto list = boxes(data, begin, end);
    if (!list) return false;
    for (const Box& box : *list) {
        const std::size_t body = box.offset + box.header, stop = box.offset + box.size;
        if (is(box, "trak") || is(box, "mdia") || is(box, "minf") || is(box, "stbl")) {
            if (!shift_offsets(data, body, stop, delta)) return false;
        } else if (is(box, "stco") || is(box, "co64")) {
            const int width = is(box, "stco") ? 4 : 8;
            if (stop - body < 8) return false;
            const std::uint64_t count = read_be(data + body + 4, 4);  // after version, flags
            if (count > (stop - body - 8) / width) return false;
            for (std::uint64_t i = 0; i < count; ++i) {
                std::uint8_t* entry = data + body + 8 + i * width;
                const std::uint64_t moved = read_be(entry, width) + delta;
                if (width == 4 && moved > 0xffffffffu) return false;
                write_be(entry, width, moved);
            }
        }
    }
    return true;
}

}  // namespace

std::string faststart(const std::string& mp4) {
    const auto* data = reinterpret_cast<const std::uint8_t*>(mp4.data());
    const auto top = boxes(data, 0, mp4.size());
    if (!top || top->size() < 3 || !is(top->front(), "ftyp") || !is(top->back(), "moov"))
        return mp4;
    for (std::size_t i = 1; i + 1 < top->size(); ++i)
        if (is((*top)[i], "moov")) return mp4;
    const Box& ftyp = top->front();
    const Box& moov = top->back();
    std::string moved = mp4.substr(moov.offset, moov.size);
    auto* m = reinterpret_cast<std::uint8_t*>(moved.data());
    if (!shift_offsets(m, moov.header, moov.size, moov.size)) return mp4;
    std::string out;
    out.reserve(mp4.size());
    out.append(mp4, 0, ftyp.size);
    out += moved;
    out.append(mp4, ftyp.size, moov.offset - ftyp.size);
    return out;
}

}  // namespace quartic::video::detail
