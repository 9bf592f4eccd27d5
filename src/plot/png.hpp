// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// PNG encoding with libpng, settings chosen for speed: the encoder is the largest cost of
// a figure (docs/design.md §4: Cairo's own writer, zlib's default level, ~34 ms for 1500×900;
// level 3 with the SUB filter ~9 ms, 26 % larger). Output is deterministic: no time chunk.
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
    // zlib level 0..9: on the paper figures level 1 writes files 3% larger than level 3
    // and takes a tenth off `quartic-report run` (measured with bench/bench_run.cpp).
    int compression = 1;
    bool sub_filter = true;     // PNG_FILTER_SUB only; false: libpng's adaptive choice of all five
    std::vector<PngText> text;  // written before the image data, in order
};

// Unpremultiplies the ARGB32 raster into 8-bit RGB (when every pixel is opaque) or RGBA
// and encodes it; dpi > 0 adds a pHYs chunk so viewers know the physical size.
std::string encode_png(const Raster& raster, double dpi = 0, const PngOptions& options = {});

// The text chunks (tEXt, zTXt, iTXt) of a whole PNG, in order, read by libpng (every
// chunk's CRC checked and the image decoded to its end). Throws Error naming what is
// wrong for bytes that are not a PNG or a PNG cut short.
std::vector<PngText> read_png_text(std::string_view bytes);

}  // namespace quartic::plot
