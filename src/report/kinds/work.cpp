// SPDX-License-Identifier: BSD-3-Clause
// The pieces of the cost estimate shared by the kinds and experiment.cpp (work.hpp).
#include "report/kinds/work.hpp"

#include "report/kinds/animation.hpp"

#include <algorithm>

namespace quartic::report {

double view_pixels(const Views& v, double width_px, double height_px) {
    if (v.count <= 0) return 0;
    const double cell_w = width_px / std::max(v.cols, 1), cell_h = height_px / std::max(v.rows, 1);
    const double w = std::min(cell_w, cell_h * v.aspect);
    return w * (w / v.aspect);
}

double views_bytes(int count, double pixels) {
    if (count <= 0) return 0;
    return pixels * (view_bytes_per_pixel + further_view_bytes_per_pixel * (count - 1));
}

double row_views_animation_bytes(int rows, double width_px, double height_px,
                                 const std::vector<AnimationFormat>& formats) {
    const double view = view_pixels({rows, rows, 2, 1, {}}, width_px, height_px);
    const double frame = raster_bytes_per_pixel * width_px * height_px;
    double bytes =
        animation_workers * (frame + views_bytes(rows, view)) + 2 * animation_workers * frame;
    for (AnimationFormat f : formats)
        bytes += (f == AnimationFormat::gif ? gif_bytes_per_pixel : mp4_bytes_per_pixel) *
                 width_px * height_px;
    return bytes;
}

double code_points(std::string_view utf8) {
    // The YAML reader hands over valid UTF-8 only (yaml_tree.cpp): each code point has
    // one byte that is not a continuation byte 10xxxxxx.
    return double(std::count_if(utf8.begin(), utf8.end(), [](char c) {
        return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
    }));
}

}  // namespace quartic::report
