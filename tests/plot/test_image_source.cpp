// SPDX-License-Identifier: BSD-3-Clause
// ImageSource: asked for the axes box in pixels at the output's resolution (fig.dpi for a
// PNG, fig.print_dpi for a PDF), drawn into the box, shown in the legend as a swatch.
#include <catch2/catch.hpp>

#include <vector>

#include "helpers.hpp"
#include "pdf_images.hpp"
#include "plot/error.hpp"
#include "plot/layout.hpp"
#include "plot/render.hpp"

using namespace quartic::plot;
using namespace plot_test;

namespace {

// One undecorated 4 × 3 in panel whose box is {12, 12, 264, 192} pt: its edges fall on
// whole pixels at 150 dpi ({25, 25, 550, 400}) and at 300 dpi ({50, 50, 1100, 800}).
Figure view_figure() {
    Figure fig(1, 1, 4, 3);
    fig.dpi = 150;
    fig.style.layout.outer_pad = 12;
    fig.panel(0, 0).decorations = false;
    return fig;
}

struct Request {
    int width, height;
};

// A source that records each request and answers with a checkerboard (red on the left
// half, blue on the right, alternating with green pixel by pixel).
ImageSource& recording_source(Axes& ax, std::vector<Request>& calls) {
    return ax.image_source([&calls](int w, int h) {
        calls.push_back({w, h});
        Raster r(w, h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                r.at(x, y) = (x + y) % 2 ? argb32(0, 255, 0)
                             : x < w / 2 ? argb32(255, 0, 0)
                                         : argb32(0, 0, 255);
        return r;
    });
}

// The sizes of the images embedded in a PDF.
std::vector<Request> pdf_image_sizes(const std::string& path) {
    std::vector<Request> sizes;
    for (const quartic::test::PdfImage& image : quartic::test::pdf_images(path))
        sizes.push_back({image.width, image.height});
    return sizes;
}

}  // namespace

TEST_CASE("a PNG at 150 dpi asks for the box's pixels and copies them 1:1", "[image_source]") {
    Figure fig = view_figure();
    std::vector<Request> calls;
    recording_source(fig.panel(0, 0), calls);
    const FigureLayout L = compute_layout(fig);
    CHECK(calls.empty());  // laying out draws nothing
    CHECK(pixel_box(L, 0) == PixelBox{25, 25, 550, 400});
    const Raster r = render_raster(fig);
    REQUIRE(calls.size() == 1);
    CHECK(calls[0].width == 550);
    CHECK(calls[0].height == 400);
    for (int y = 0; y < 400; ++y)
        for (int x = 0; x < 550; ++x) {
            const std::uint32_t want = (x + y) % 2 ? argb32(0, 255, 0)
                                       : x < 275   ? argb32(255, 0, 0)
                                                   : argb32(0, 0, 255);
            REQUIRE(r.at(25 + x, 25 + y) == want);
        }
    for (int x = 25; x < 575; ++x) {  // and nothing of it outside the box
        REQUIRE(is_white(r.at(x, 24)));
        REQUIRE(is_white(r.at(x, 425)));
    }
    fig.dpi = 72;
    render_raster(fig);
    REQUIRE(calls.size() == 2);
    CHECK(calls[1].width == 264);
    CHECK(calls[1].height == 192);
}

TEST_CASE("a PDF asks at print_dpi and carries the image at that resolution", "[image_source]") {
    ScratchDir dir;
    Figure fig = view_figure();
    std::vector<Request> calls;
    recording_source(fig.panel(0, 0), calls);
    CHECK(fig.print_dpi == 300);
    write_bytes(dir.file("300.pdf"), render_pdf_bytes(fig));
    REQUIRE(calls.size() == 1);
    CHECK(calls[0].width == 1100);
    CHECK(calls[0].height == 800);
    const std::vector<Request> embedded = pdf_image_sizes(dir.file("300.pdf"));
    REQUIRE(embedded.size() == 1);
    CHECK(embedded[0].width == 1100);
    CHECK(embedded[0].height == 800);
    // Drawn into the box: poppler at 72 dpi sees red (with green) left, blue right.
    run("pdftoppm -r 72 -png -singlefile " + dir.file("300.pdf") + " " + dir.file("page"));
    const Decoded page(dir.file("page.png"));
    REQUIRE(page.ok());
    REQUIRE(page.width() == 288);
    const std::uint32_t left = page.at(12 + 66, 12 + 96), right = page.at(12 + 198, 12 + 96);
    CHECK(red(left) > 100);
    CHECK(blue(left) < 20);
    CHECK(blue(right) > 100);
    CHECK(red(right) < 20);
    CHECK(is_white(page.at(6, 108)));  // the margin left of the box

    fig.print_dpi = 144;
    write_bytes(dir.file("144.pdf"), render_pdf_bytes(fig));
    REQUIRE(calls.size() == 2);
    CHECK(calls[1].width == 528);
    CHECK(calls[1].height == 384);
    const std::vector<Request> at144 = pdf_image_sizes(dir.file("144.pdf"));
    REQUIRE(at144.size() == 1);
    CHECK(at144[0].width == 528);

    // A box off whole points and pixels ({12.5, 12.5, 263, 191} pt, 52.08 to 1147.92 px
    // across at 300 dpi): its edges are rounded, and the PDF carries that very image, not
    // a copy padded out to the whole points around the box (as Cairo embeds a padded one).
    fig.style.layout.outer_pad = 12.5;
    fig.print_dpi = 300;
    write_bytes(dir.file("off.pdf"), render_pdf_bytes(fig));
    REQUIRE(calls.size() == 3);
    CHECK(calls[2].width == 1096);
    CHECK(calls[2].height == 796);
    const std::vector<Request> off = pdf_image_sizes(dir.file("off.pdf"));
    REQUIRE(off.size() == 1);
    CHECK(off[0].width == 1096);
    CHECK(off[0].height == 796);
}

TEST_CASE("an image source must answer with the size it was asked for", "[image_source]") {
    Figure fig = view_figure();
    fig.panel(0, 0).image_source([](int, int) { return Raster(10, 10); });
    CHECK_THROWS_WITH(render_png_bytes(fig),
                      Catch::Contains("asked for 550x400") && Catch::Contains("10x10"));
    CHECK_THROWS_AS(render_pdf_bytes(fig), Error);
}

TEST_CASE("a labelled image shows a legend entry with its swatch", "[image_source]") {
    Figure fig = view_figure();
    Axes& ax = fig.panel(0, 0);
    ax.legend.position = LegendPos::upper_left;
    auto& src =
        ax.image_source([](int w, int h) { return Raster(w, h, argb32(0, 0, 255)); }, "body");
    src.swatch = rgb(0xff0000);
    const FigureLayout L = compute_layout(fig);
    const Rect& legend = L.panels[0].legend;
    REQUIRE_FALSE(legend.empty());
    const Raster r = render_raster(fig);
    const LegendStyle& ls = fig.style.legend;
    // The swatch sits in the middle of the sample slot, a square of 0.75 legend font sizes.
    const double cx = legend.x + ls.padding + ls.handle_length / 2, cy = legend.y + legend.h / 2;
    auto px = [&](double x, double y) { return r.at(int(x * L.scale), int(y * L.scale)); };
    CHECK(px(cx, cy) == argb32(255, 0, 0));
    CHECK(px(cx + 2, cy - 2) == argb32(255, 0, 0));
    const std::uint32_t beside = px(legend.x + ls.padding + 1, cy);  // in the slot, off the swatch
    CHECK(red(beside) < 250);
    CHECK(blue(beside) > 200);  // the legend's translucent white over the blue image
    // Without a label, no legend.
    src.label.clear();
    CHECK(compute_layout(fig).panels[0].legend.empty());
}
