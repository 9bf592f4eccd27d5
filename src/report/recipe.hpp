// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// `quartic-report recipe FIGURE.png|FIGURE.json` (docs/design.md §3, "Provenance and
// recipe"): the experiment a figure carries, read from bytes nobody vouches for. Only a
// regular file is opened; a file beyond recipe_limits is refused before it is read; no
// length found in the file is allocated before it is checked against the bytes left and
// the limits; a PNG's image data is skipped unread (never inflated). The text is given
// back only when its SHA-256 is the one recorded beside it, it is carried once, and it
// is text `run` reads (no control character but tab, line feed and carriage return).
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace quartic::report {

// What recipe reads at most, in bytes.
struct RecipeLimits {
    std::uint64_t png;    // a whole PNG
    std::uint64_t chunk;  // one PNG chunk other than image data (IDAT)
    std::uint64_t json;   // a whole JSON
};
extern const RecipeLimits recipe_limits;

// The experiment text of the bytes of a PNG or JSON written by `run`. Throws
// std::invalid_argument saying what is wrong, quoting nothing of the bytes.
std::string recipe_of_bytes(std::string_view bytes);

// The same from a file: anything but a regular file is refused at once, before a read.
std::string recipe_of(const std::filesystem::path& file);

}  // namespace quartic::report
