// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// PNG encoding: the rows, unfiltered, compressed as one zlib stream by libdeflate and
// written into their chunks by libpng (docs/design.md §4). Output is deterministic: no
// time chunk, and the same bytes on any thread.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "plot/raster.hpp"

namespace quartic::plot {

// A text chunk: iTXt, uncompressed, UTF-8 (keyword of 1 to 79 Latin-1 characters).
struct PngText {
    std::string key, value;
    friend bool operator==(const PngText&, const PngText&) = default;
};

struct PngOptions {
    // libdeflate level 0..12. On the fourteen figures level 3 without a filter writes 20%
    // fewer bytes than zlib's level 1 with SUB (what libpng wrote before) and is the
    // fastest of libdeflate's levels 1 to 6 with any of the filters NONE, SUB and UP.
    int compression = 3;
    std::vector<PngText> text;  // written before the image data, in order
};

// Unpremultiplies the ARGB32 raster into 8-bit RGB (when every pixel is opaque) or RGBA
// and encodes it; dpi > 0 adds a pHYs chunk so viewers know the physical size.
std::string encode_png(const Raster& raster, double dpi = 0, const PngOptions& options = {});
// The same bytes, written through the raster's own storage where they fit (an opaque
// image), which leaves its pixels unspecified: no second image-sized buffer.
std::string encode_png(Raster&& raster, double dpi = 0, const PngOptions& options = {});

// The text chunks (tEXt, zTXt, iTXt) of a whole PNG, in order, read by libpng (every
// chunk's CRC checked and the image decoded to its end). Throws Error naming what is
// wrong for bytes that are not a PNG or a PNG cut short.
std::vector<PngText> read_png_text(std::string_view bytes);

}  // namespace quartic::plot
