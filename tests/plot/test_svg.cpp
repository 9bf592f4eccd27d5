// SPDX-License-Identifier: BSD-3-Clause
// SVG output: well-formed XML (xmllint, Debian libxml2-utils), the figure's size in
// points and its viewBox, an image artist embedded at print_dpi, and the same bytes
// whatever the process drew before (Cairo's process-wide ids renumbered).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "demo_figure.hpp"
#include "helpers.hpp"
#include "plot/render.hpp"

using namespace quartic::plot;
using namespace plot_test;

namespace {

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

// A figure with one image artist of 30 x 20 pixels per inch of its box.
Figure with_image() {
    Figure fig = demo::grid_3x3();
    fig.print_dpi = 72;
    fig.panel(0, 0).image_source([](int w, int h) {
        Raster r(w, h);
        for (auto& p : r.pixels) p = argb32(200, 30, 30);
        return r;
    });
    return fig;
}

}  // namespace

TEST_CASE("SVG: XML of the figure's size, with its images, the same bytes in any process",
          "[render][svg]") {
    const Figure fig = with_image();
    const std::string svg = render_svg_bytes(fig);
    const std::string size =
        fmt::format("width=\"{}pt\" height=\"{}pt\" viewBox=\"0 0 {} {}\"", fig.width_in * 72,
                    fig.height_in * 72, fig.width_in * 72, fig.height_in * 72);
    CHECK(svg.find(size) != std::string::npos);
    CHECK(count(svg, "<image ") == count(render_svg_bytes(demo::grid_3x3()), "<image ") + 1);
    CHECK(svg.find("data:image/png;base64,") != std::string::npos);
    // Other surfaces made first shift Cairo's ids; the output does not move.
    (void)render_pdf_bytes(demo::grid_3x3());
    (void)render_png_bytes(demo::grid_3x3());
    CHECK(render_svg_bytes(with_image()) == svg);
    CHECK(svg.find("id=\"surface1\"") != std::string::npos);
    CHECK(svg.find("id=\"image1\"") != std::string::npos);
    if (std::system("xmllint --version > /dev/null 2>&1") != 0) {
        WARN("xmllint (Debian libxml2-utils) is not installed: the XML check is skipped");
        return;
    }
    ScratchDir dir;
    std::ofstream(dir.file("f.svg"), std::ios::binary) << svg;
    CHECK(std::system(("xmllint --noout " + dir.file("f.svg")).c_str()) == 0);
}
