// SPDX-License-Identifier: BSD-3-Clause
#include "video/detail/gif_lzw.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace quartic::video::detail {
namespace {

constexpr std::uint32_t last_code = 4095;     // 12-bit codes (GIF89a appendix F)
constexpr int table_bits = 14;                // 16384 slots for at most 4093 entries
constexpr std::uint32_t empty = 0xffffffffu;  // no key reaches 0xfffff: prefixes stay below 4095

// Fibonacci hashing of a 20-bit key onto the table's slots.
inline std::uint32_t slot_of(std::uint32_t key) { return (key * 2654435761u) >> (32 - table_bits); }

// How many of pixels[i..count) equal v under mask, eight at a time while they do.
std::size_t run_at(const std::uint8_t* pixels, std::size_t i, std::size_t count, std::uint8_t v,
                   std::uint8_t mask) {
    const std::uint64_t ones = 0x0101010101010101ull, want = ones * v, bits = ones * mask;
    std::size_t n = 0;
    for (std::uint64_t word; i + n + 8 <= count; n += 8) {
        std::memcpy(&word, pixels + i + n, 8);
        if (((word ^ want) & bits) != 0) break;
    }
    while (i + n < count && (pixels[i + n] & mask) == v) ++n;
    return n;
}

// Codes packed least significant bit first, as GIF's LZW stream is.
struct Packer {
    std::vector<std::uint8_t>& bytes;
    std::uint64_t bits = 0;
    int held = 0;
    int width;

    void put(std::uint32_t code) {
        bits |= std::uint64_t(code) << held;
        held += width;
        for (; held >= 8; held -= 8, bits >>= 8) bytes.push_back(std::uint8_t(bits));
    }
    void finish() {
        if (held > 0) bytes.push_back(std::uint8_t(bits));
        held = 0;
    }
};

// The packed bytes as GIF's data sub-blocks: a length byte, then up to 255 bytes.
void append_blocks(const std::vector<std::uint8_t>& bytes, std::string& out) {
    for (std::size_t at = 0; at < bytes.size(); at += 255) {
        const std::size_t n = std::min<std::size_t>(255, bytes.size() - at);
        out.push_back(char(n));
        out.append(reinterpret_cast<const char*>(bytes.data() + at), n);
    }
}

}  // namespace

void GifLzw::restart_tables(std::uint32_t clear) {
    table_.assign(std::size_t(1) << table_bits, empty);
    runs_.assign(last_code + 1, Run{});
    run_codes_.resize(clear);
    for (std::uint32_t v = 0; v < clear; ++v) {
        runs_[v] = {std::uint8_t(v), 1};
        run_codes_[v].assign(1, std::uint16_t(v));
    }
}

std::size_t GifLzw::follow_run(const std::uint8_t* pixels, std::size_t i, std::size_t count,
                               std::uint8_t mask, std::uint32_t& prefix) const {
    const Run run = runs_[prefix];
    const auto& codes = run_codes_[run.pixel];
    const std::size_t more = run_at(pixels, i, count, run.pixel, mask);
    const std::size_t reach = std::min(run.length + more, codes.size());
    prefix = codes[reach - 1];
    return i + (reach - run.length);
}

std::uint32_t GifLzw::slot_for(std::uint32_t key) const {
    std::uint32_t slot = slot_of(key);
    while (table_[slot] != empty && table_[slot] >> 12 != key)
        slot = (slot + 1) & ((1u << table_bits) - 1);
    return slot;
}

void GifLzw::add(std::uint32_t slot, std::uint32_t key, std::uint32_t code) {
    table_[slot] = key << 12 | code;
    const Run run = runs_[key >> 8];
    const auto pixel = std::uint8_t(key);
    if (run.length > 0 && run.pixel == pixel) {
        runs_[code] = {pixel, std::uint16_t(run.length + 1)};
        run_codes_[pixel].push_back(std::uint16_t(code));
    }
}

void GifLzw::encode(const std::uint8_t* pixels, std::size_t count, int bits_per_pixel,
                    std::string& out) {
    if (count == 0 || bits_per_pixel < 2 || bits_per_pixel > 8)
        throw std::invalid_argument("GifLzw::encode: no pixels, or bits per pixel not in 2..8");
    const std::uint32_t clear = 1u << bits_per_pixel, end = clear + 1;
    const auto mask = std::uint8_t((1u << bits_per_pixel) - 1);
    std::uint32_t next = end + 1, limit = 0;
    bytes_.clear();
    Packer packer{bytes_, 0, 0, 0};
    auto restart = [&] {
        next = end + 1;
        packer.width = bits_per_pixel + 1;
        limit = 1u << packer.width;
        restart_tables(clear);
    };
    // giflib widens after writing a code, from the next free code before its entry is made.
    auto put = [&](std::uint32_t code) {
        packer.put(code);
        if (next >= limit && code <= last_code) limit = 1u << ++packer.width;
    };
    restart();
    put(clear);
    std::uint32_t prefix = pixels[0] & mask;
    for (std::size_t i = 1; i < count;) {
        const Run run = runs_[prefix];
        if (run.length > 0 && run.pixel == (pixels[i] & mask)) {
            i = follow_run(pixels, i, count, mask, prefix);
            if (i == count || (pixels[i] & mask) != run.pixel) continue;
        }
        const std::uint32_t key = prefix << 8 | (pixels[i++] & mask);
        const std::uint32_t slot = slot_for(key);
        if (table_[slot] != empty) {  // the string goes on
            prefix = table_[slot] & 0xfff;
            continue;
        }
        put(key >> 8);
        prefix = key & 0xff;
        if (next < last_code) {
            add(slot, key, next++);
        } else {  // the table is full: start again, as the decoder will
            put(clear);
            restart();
        }
    }
    put(prefix);
    put(end);
    packer.finish();
    append_blocks(bytes_, out);
}

}  // namespace quartic::video::detail
