#pragma once
// PNG encoding with libpng, settings chosen for speed: the encoder is the largest cost of
// a figure (docs/design.md §4: Cairo's own writer, zlib's default level, ~34 ms for 1500×900;
// level 3 with the SUB filter ~9 ms, 26 % larger). Output is deterministic: no time chunk.
#include <string>

#include "plot/raster.hpp"

namespace quartic::plot {

struct PngOptions {
    // zlib level 0..9: on the paper figures level 1 writes files 3% larger than level 3
    // and takes a tenth off `quartic-report run` (measured with bench/bench_run.cpp).
    int compression = 1;
    bool sub_filter = true;  // PNG_FILTER_SUB only; false: libpng's adaptive choice of all five
};

// Unpremultiplies the ARGB32 raster into 8-bit RGB (when every pixel is opaque) or RGBA
// and encodes it; dpi > 0 adds a pHYs chunk so viewers know the physical size.
std::string encode_png(const Raster& raster, double dpi = 0, const PngOptions& options = {});

}  // namespace quartic::plot
