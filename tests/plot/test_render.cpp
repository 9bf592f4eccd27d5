// SPDX-License-Identifier: BSD-3-Clause
// Rasterized and PDF output: sizes, ink where the layout puts panels, a line at the
// pixel its data coordinate names, pages and embedded fonts as poppler sees them,
// byte-identical repeats.
#include <catch2/catch.hpp>

#include <thread>

#include "demo_figure.hpp"
#include "helpers.hpp"
#include "plot/layout.hpp"
#include "plot/render.hpp"

using namespace quartic::plot;
using namespace plot_test;

namespace {

// One panel on [0,1]², no grid, no margins, a pure red horizontal line at y = 0.25 and a
// pure blue vertical one at x = 0.8.
Figure crosshair() {
    Figure fig(1, 1, 4, 3);
    fig.dpi = 100;
    Axes& ax = fig.panel(0, 0);
    ax.grid = false;
    ax.x.min = 0;
    ax.x.max = 1;
    ax.y.min = 0;
    ax.y.max = 1;
    auto& h = ax.line({0, 1}, {0.25, 0.25});
    h.color = rgb(0xff0000);
    h.width = 2;
    auto& v = ax.line({0.8, 0.8}, {0, 1});
    v.color = rgb(0x0000ff);
    v.width = 2;
    return fig;
}

// The frame (#262626, antialiased over one or two pixels) is grey; the lines are not.
bool grey(std::uint32_t p) {
    return red(p) < 200 && std::abs(red(p) - green(p)) < 8 && std::abs(green(p) - blue(p)) < 8;
}

}  // namespace

TEST_CASE("PNG size is round(inches x dpi)", "[render]") {
    Figure fig = crosshair();
    CHECK(png_size(render_png_bytes(fig)) == std::pair<std::uint32_t, std::uint32_t>{400, 300});
    fig.width_in = 3.3;
    fig.height_in = 2.1;
    fig.dpi = 150;
    CHECK(png_size(render_png_bytes(fig)) == std::pair<std::uint32_t, std::uint32_t>{495, 315});
    const Raster r = render_raster(demo::grid_3x3());
    CHECK(r.width == 1500);
    CHECK(r.height == 900);
}

TEST_CASE("a line drawn at a data coordinate lands on its pixel", "[render]") {
    ScratchDir dir;
    write_bytes(dir.file("cross.png"), render_png_bytes(crosshair()));
    const Decoded img(dir.file("cross.png"));
    REQUIRE(img.ok());
    // Find the frame from the pixels alone: walk from inside the box outwards to the
    // first grey pixels in each direction and take the middle of that grey run.
    const int cx = img.width() / 2 - 37, cy = img.height() / 2 + 11;
    auto walk = [&](int x, int y, int dx, int dy) {
        auto inside = [&] { return x >= 0 && y >= 0 && x < img.width() && y < img.height(); };
        while (inside() && !grey(img.at(x, y))) x += dx, y += dy;
        const int first = dx ? x : y;
        while (inside() && grey(img.at(x, y))) x += dx, y += dy;
        REQUIRE(inside());
        return 0.5 * (first + (dx ? x : y) - (dx + dy));
    };
    const double left = walk(cx, cy, -1, 0), right = walk(cx, cy, 1, 0);
    const double top = walk(cx, cy, 0, -1), bottom = walk(cx, cy, 0, 1);
    REQUIRE(right - left > 200);
    REQUIRE(bottom - top > 150);
    // y = 0.25 is a quarter of the way up from the bottom frame line; x = 0.8 is 80 % across.
    const int row = static_cast<int>(std::lround(bottom - 0.25 * (bottom - top)));
    const int col = static_cast<int>(std::lround(left + 0.8 * (right - left)));
    const std::uint32_t on_h = img.at(cx, row);
    CHECK(red(on_h) > 240);
    CHECK(green(on_h) < 15);
    const std::uint32_t on_v = img.at(col, cy);
    CHECK(blue(on_v) > 240);
    CHECK(red(on_v) < 15);
    // A 2 pt line is 2.8 px at 100 dpi: 4 px away is background.
    CHECK(is_white(img.at(cx, row - 4)));
    CHECK(is_white(img.at(cx, row + 4)));
    CHECK(is_white(img.at(col - 4, cy)));
    CHECK(is_white(img.at(col + 4, cy)));
}

TEST_CASE("every panel of the demo has ink inside its box", "[render]") {
    const Figure fig = demo::grid_3x3();
    const FigureLayout L = compute_layout(fig);
    const Raster r = render_raster(fig);
    for (std::size_t p = 0; p < L.panels.size(); ++p) {
        INFO("panel " << p);
        const Rect b = L.panels[p].box;
        // Inside the frame by 3 px, in pixels.
        const int x0 = int(b.x * L.scale) + 3, x1 = int(b.right() * L.scale) - 3;
        const int y0 = int(b.y * L.scale) + 3, y1 = int(b.bottom() * L.scale) - 3;
        long ink = 0, light = 0;
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) {
                const std::uint32_t px = r.at(x, y);
                if (red(px) < 200 || blue(px) < 200)
                    ++ink;  // curves, fills, markers (not the light grid)
                if (!is_white(px)) ++light;
            }
        const long area = long(x1 - x0) * (y1 - y0);
        CHECK(ink > area / 50);
        CHECK(light < area);  // and not a solid block
    }
}

TEST_CASE("rendering twice gives identical bytes, also from two threads", "[render]") {
    const Figure fig = demo::grid_3x3();
    const std::string png = render_png_bytes(fig);
    const std::string pdf = render_pdf_bytes(fig);
    CHECK(render_png_bytes(fig) == png);
    CHECK(render_pdf_bytes(fig) == pdf);
    std::string png2, pdf2;
    std::thread t([&] {
        png2 = render_png_bytes(fig);
        pdf2 = render_pdf_bytes(fig);
    });
    const std::string png3 = render_png_bytes(fig);
    t.join();
    CHECK(png2 == png);
    CHECK(png3 == png);
    CHECK(pdf2 == pdf);
}

TEST_CASE("a PNG drawn after a larger and a translucent one has its own bytes", "[render]") {
    // Rasters are drawn into kept storage, which any thread takes again: what an earlier
    // figure left, on this thread or another, must not show.
    const Figure small = demo::grid_3x3();
    const std::string alone = render_png_bytes(small);
    Figure large = demo::grid_3x3();
    large.width_in *= 2;
    large.dpi = 200;
    (void)render_png_bytes(large);
    CHECK(render_png_bytes(small) == alone);
    std::thread([&] { (void)render_png_bytes(large); }).join();
    CHECK(render_png_bytes(small) == alone);
    Figure clear = demo::grid_3x3();
    clear.style.background = Color{1, 1, 1, 0.25};
    (void)render_png_bytes(clear);
    CHECK(render_png_bytes(small) == alone);
}

TEST_CASE("a figure drawn after others on a thread has the bytes it has on a fresh one",
          "[render]") {
    // Each thread keeps its text engines (one per target and scale) and their layouts.
    const Figure fig = demo::grid_3x3();
    struct Bytes {
        std::string png, pdf, svg;
        Rect suptitle;
    };
    const auto draw = [&] {
        return Bytes{render_png_bytes(fig), render_pdf_bytes(fig), render_svg_bytes(fig),
                     compute_layout(fig).suptitle};
    };
    Bytes fresh, after;
    std::thread([&] { fresh = draw(); }).join();
    std::thread([&] {
        for (double dpi : {100.0, 200.0, 72.0}) {
            Figure other = demo::two_rows();
            other.dpi = dpi;
            other.suptitle = "<i>Another</i> title, wrapped over the width of the figure";
            (void)render_png_bytes(other);
            (void)render_pdf_bytes(other);
            (void)compute_layout(other);
        }
        (void)render_svg_bytes(demo::grid_12(50));
        after = draw();
    }).join();
    CHECK(after.png == fresh.png);
    CHECK(after.pdf == fresh.pdf);
    CHECK(after.svg == fresh.svg);
    CHECK(after.suptitle.w == fresh.suptitle.w);
    CHECK(after.suptitle.h == fresh.suptitle.h);
}

TEST_CASE("a multi-page PDF: pages, sizes, metadata and embedded DejaVu fonts", "[render]") {
    ScratchDir dir;
    TextPage page;
    page.title = "Parameters";
    page.blocks.push_back(
        Paragraph{"<i>σ</i> = +1, <i>γ</i> = −1, <i>ε</i> = −0.25, <i>Ω</i>₀ ≈ 1.2"});
    std::vector<Page> pages{demo::grid_3x3(), crosshair(), page};
    PdfMetadata meta;
    meta.title = "quartic test";
    meta.author = "plot_tests";
    meta.date = "2024-05-06T07:08:09Z";
    const std::string path = dir.file("doc.pdf");
    write_bytes(path, render_pdf_bytes(pages, meta));
    const std::string info = run("pdfinfo " + path);
    CHECK_THAT(info, Catch::Contains("Pages:           3"));
    CHECK_THAT(info, Catch::Contains("Title:           quartic test"));
    CHECK_THAT(info, Catch::Contains("Author:          plot_tests"));
    CHECK_THAT(info, Catch::Contains("CreationDate:    Mon May  6 07:08:09 2024 UTC"));
    const std::string sizes = run("pdfinfo -f 1 -l 3 " + path);
    CHECK_THAT(sizes, Catch::Contains("Page    1 size:  720 x 432 pts"));
    CHECK_THAT(sizes, Catch::Contains("Page    2 size:  288 x 216 pts"));
    CHECK_THAT(sizes, Catch::Contains("Page    3 size:  595.44 x 841.68 pts"));
    // Every font is an embedded DejaVu Serif subset: Greek, ₀ and − caused no fallback.
    std::istringstream fonts(run("pdffonts " + path));
    std::string line;
    int n = 0;
    std::getline(fonts, line);
    std::getline(fonts, line);
    while (std::getline(fonts, line)) {
        INFO(line);
        CHECK_THAT(line, Catch::Contains("+DejaVuSerif"));
        CHECK_THAT(line, Catch::Contains(" yes yes "));  // embedded, subset
        ++n;
    }
    CHECK(n >= 2);  // upright and italic at least
}

TEST_CASE("a box-filling image of pixel_box size is copied 1:1", "[render]") {
    Figure fig(1, 2, 6, 3);
    fig.dpi = 120;
    fig.panel(0, 1).line({0, 1}, {0, 1});
    Axes& view = fig.panel(0, 0);
    view.decorations = false;
    view.title = "3D view";
    const FigureLayout L = compute_layout(fig);
    const PixelBox pb = pixel_box(L, 0);
    REQUIRE(pb.width > 100);
    Raster checker(pb.width, pb.height);
    for (int y = 0; y < pb.height; ++y)
        for (int x = 0; x < pb.width; ++x)
            checker.at(x, y) = (x + y) % 2 ? argb32(255, 0, 0) : argb32(0, 0, 255);
    view.image(checker);
    const Raster r = render_raster(fig);
    for (int y = 0; y < pb.height; ++y)
        for (int x = 0; x < pb.width; ++x) REQUIRE(r.at(pb.x + x, pb.y + y) == checker.at(x, y));
    // Nothing of it outside the box: the pixel rows just above and below are background.
    for (int x = 0; x < pb.width; ++x) {
        REQUIRE(is_white(r.at(pb.x + x, pb.y - 1)));
        REQUIRE(is_white(r.at(pb.x + x, pb.y + pb.height)));
    }
    // No decorations: no tick labels in the layout.
    CHECK(L.panels[0].x.label_boxes.empty());
    CHECK(L.panels[0].y.label_boxes.empty());
}

TEST_CASE("curves running far off the axes are clipped to the box", "[render]") {
    Figure fig(1, 2, 6, 3);
    fig.dpi = 100;
    for (int c = 0; c < 2; ++c) {
        Axes& ax = fig.panel(0, c);
        ax.grid = false;
        ax.legend.show = false;
        ax.y.min = c ? 1e-3 : -1;
        ax.y.max = c ? 10 : 1;
        ax.y.scale = c ? Scale::log : Scale::linear;
        // A quartic that leaves the box, an overflowing value, a NaN gap, a negative
        // value on the log axis, an infinite one.
        std::vector<double> x, y;
        for (int i = 0; i <= 200; ++i) {
            const double q = -3 + 6.0 * i / 200;
            x.push_back(q);
            y.push_back(i == 50    ? 1e300
                        : i == 100 ? NAN
                        : i == 120 ? -5
                        : i == 150 ? INFINITY
                                   : q * q * q * q / 2);
        }
        ax.x.min = -1.5;
        ax.x.max = 1.5;
        ax.line(x, y).color = rgb(0xff0000);
        auto& area = ax.area(x, y, c ? 1e-3 : 0.0);
        area.color = rgb(0xff0000);
    }
    const FigureLayout L = compute_layout(fig);
    const Raster r = render_raster(fig);
    std::vector<PixelBox> boxes{pixel_box(L, 0), pixel_box(L, 1)};
    long red_inside = 0;
    for (int y = 0; y < r.height; ++y)
        for (int x = 0; x < r.width; ++x) {
            const std::uint32_t p = r.at(x, y);
            const bool reddish = red(p) > green(p) + 40;
            bool inside = false;
            for (const PixelBox& b : boxes)
                inside =
                    inside || (x >= b.x && x < b.x + b.width && y >= b.y && y < b.y + b.height);
            if (reddish && !inside) FAIL("red outside the boxes at " << x << ", " << y);
            red_inside += reddish && inside;
        }
    CHECK(red_inside > 1000);
}
