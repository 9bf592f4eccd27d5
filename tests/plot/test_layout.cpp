// SPDX-License-Identifier: BSD-3-Clause
// Layout: every decoration inside the figure, no two panels' decorations overlapping,
// margins that grow with what they hold.
#include <catch2/catch.hpp>

#include "demo_figure.hpp"
#include "plot/error.hpp"
#include "plot/layout.hpp"
#include "plot/markup.hpp"

using namespace quartic::plot;

namespace {

Figure one_panel() {
    Figure fig(1, 1, 5, 3.5);
    fig.panel(0, 0).line({0, 1, 2}, {0, 1, 0.5});
    return fig;
}

void check_inside_figure(const FigureLayout& L) {
    const Rect page{0, 0, L.width, L.height};
    for (std::size_t p = 0; p < L.panels.size(); ++p) {
        INFO("panel " << p);
        const PanelLayout& pl = L.panels[p];
        if (!pl.visible) continue;
        CHECK(page.contains(pl.extent));
        CHECK(pl.extent.contains(pl.box));
        for (const Rect& r : {pl.title, pl.x_label, pl.y_label, pl.legend})
            if (!r.empty()) CHECK(pl.extent.contains(r));
        for (const Rect& r : pl.x.label_boxes) CHECK(pl.extent.contains(r));
        for (const Rect& r : pl.y.label_boxes) CHECK(pl.extent.contains(r));
    }
    if (!L.suptitle.empty()) CHECK(page.contains(L.suptitle));
    if (!L.caption.empty()) CHECK(page.contains(L.caption));
}

void check_no_overlaps(const FigureLayout& L) {
    for (std::size_t p = 0; p < L.panels.size(); ++p)
        for (std::size_t q = p + 1; q < L.panels.size(); ++q) {
            INFO("panels " << p << " and " << q);
            CHECK_FALSE(L.panels[p].extent.overlaps(L.panels[q].extent));
        }
    for (const PanelLayout& pl : L.panels) {
        CHECK_FALSE(pl.extent.overlaps(L.suptitle));
        // Tick labels of one axis never touch each other.
        for (const auto* boxes : {&pl.x.label_boxes, &pl.y.label_boxes})
            for (std::size_t i = 1; i < boxes->size(); ++i)
                CHECK_FALSE((*boxes)[i - 1].overlaps((*boxes)[i]));
        // Tick labels stay off the axes box and the title.
        for (const Rect& r : pl.x.label_boxes) CHECK_FALSE(r.overlaps(pl.box));
        for (const Rect& r : pl.y.label_boxes) CHECK_FALSE(r.overlaps(pl.box));
        CHECK_FALSE(pl.title.overlaps(pl.box));
        CHECK_FALSE(pl.x_label.overlaps(pl.box));
        CHECK_FALSE(pl.y_label.overlaps(pl.box));
    }
}

}  // namespace

TEST_CASE("the 3x3 demo: all text inside the figure, panels apart", "[layout]") {
    const FigureLayout L = compute_layout(demo::grid_3x3());
    CHECK(L.width == 720);
    CHECK(L.height == 432);
    CHECK(L.scale == Approx(150.0 / 72));
    check_inside_figure(L);
    check_no_overlaps(L);
    // A uniform grid: equal boxes, rows and columns aligned.
    for (const PanelLayout& pl : L.panels) {
        CHECK(pl.box.w == Approx(L.panels[0].box.w));
        CHECK(pl.box.h == Approx(L.panels[0].box.h));
    }
    CHECK(L.panels[1].box.y == Approx(L.panels[0].box.y));
    CHECK(L.panels[3].box.x == Approx(L.panels[0].box.x));
    // Legends sit inside their boxes.
    for (const PanelLayout& pl : L.panels)
        if (!pl.legend.empty()) CHECK(pl.box.contains(pl.legend));
}

TEST_CASE("the 12-panel demo: all text inside, panels apart", "[layout]") {
    const FigureLayout L = compute_layout(demo::grid_12(50));
    check_inside_figure(L);
    check_no_overlaps(L);
}

TEST_CASE("margins grow with what they hold", "[layout]") {
    Figure fig = one_panel();
    const Rect bare = compute_layout(fig).panels[0].box;

    fig.panel(0, 0).y.label = "displacement <i>q</i>";
    const Rect with_ylabel = compute_layout(fig).panels[0].box;
    CHECK(with_ylabel.x > bare.x + 8);  // a 10 pt line of text
    CHECK(with_ylabel.right() == Approx(bare.right()));

    fig.panel(0, 0).y.ticks = {0, 0.5, 1};
    fig.panel(0, 0).y.tick_labels = {"zero", "one half", "one"};
    const Rect long_ticks = compute_layout(fig).panels[0].box;
    CHECK(long_ticks.x > with_ylabel.x + 20);

    fig.panel(0, 0).x.label = "time <i>τ</i>";
    const Rect with_xlabel = compute_layout(fig).panels[0].box;
    CHECK(with_xlabel.bottom() < long_ticks.bottom() - 8);
    CHECK(with_xlabel.y == Approx(long_ticks.y));

    fig.panel(0, 0).title = "(+1, " + minus_sign + "1)";
    const Rect with_title = compute_layout(fig).panels[0].box;
    CHECK(with_title.y > with_xlabel.y + 8);

    fig.suptitle = "Figure 1";
    const FigureLayout L = compute_layout(fig);
    CHECK(L.panels[0].box.y > with_title.y + 10);
    check_inside_figure(L);
    check_no_overlaps(L);
}

TEST_CASE("a title longer than its box wraps instead of spilling", "[layout]") {
    Figure fig(1, 3, 6, 3);
    fig.panel(0, 1).title = "a very long title that cannot possibly fit above one narrow panel";
    const FigureLayout L = compute_layout(fig);
    const PanelLayout& mid = L.panels[1];
    CHECK(mid.title.w <= mid.box.w + 1e-9);
    CHECK(mid.title.h > 2 * 11);  // more than one 11 pt line
    check_no_overlaps(L);
    // Its neighbours' boxes moved down with it (rows align).
    CHECK(L.panels[0].box.y == Approx(mid.box.y));
}

TEST_CASE("shared axes: one range per column/row, labels only outside", "[layout]") {
    Figure fig(2, 2, 6, 4);
    fig.share_x = true;
    fig.share_y = true;
    fig.panel(0, 0).line({0, 1}, {0, 1});
    fig.panel(0, 1).line({0, 3}, {-2, 1});
    fig.panel(1, 0).line({-1, 1}, {5, 6});
    fig.panel(1, 1).line({0, 1}, {0, 1});
    const std::string x_label(1, 'x'), y_label(1, 'y');
    for (auto& p : fig.panels) {
        p.x.margin = 0;
        p.y.margin = 0;
        p.x.label = x_label;
        p.y.label = y_label;
    }
    const FigureLayout L = compute_layout(fig);
    // Column 0 spans x in [-1, 1] from both panels; row 0 spans y in [-2, 1].
    CHECK(L.panels[0].x.range == Range{-1, 1});
    CHECK(L.panels[2].x.range == Range{-1, 1});
    CHECK(L.panels[1].x.range == Range{0, 3});
    CHECK(L.panels[0].y.range == Range{-2, 1});
    CHECK(L.panels[1].y.range == Range{-2, 1});
    CHECK(L.panels[2].y.range == Range{0, 6});
    CHECK_FALSE(L.panels[0].x.tick_labels_shown);
    CHECK(L.panels[2].x.tick_labels_shown);
    CHECK_FALSE(L.panels[1].y.tick_labels_shown);
    CHECK(L.panels[0].y.tick_labels_shown);
    CHECK(L.panels[0].x_label.empty());
    CHECK_FALSE(L.panels[2].x_label.empty());
    CHECK(L.panels[3].y_label.empty());
    check_inside_figure(L);
    check_no_overlaps(L);
}

TEST_CASE("axis ranges: fixed ends, sticky bars, log axes", "[layout]") {
    Figure fig(1, 3, 9, 3);
    Axes& a = fig.panel(0, 0);
    a.line({0, 10}, {0, 1});
    a.x.min = 2;  // the fixed end wins, the other follows the data (with margin)
    Axes& b = fig.panel(0, 1);
    b.bars({1, 2, 3}, {4, 2, 1}, 0.8);
    Axes& c = fig.panel(0, 2);
    c.y.scale = Scale::log;
    c.y.min = 1e-3;
    c.y.max = 10;
    c.bars({1, 2}, {1, 0.01}, 0.5);
    const FigureLayout L = compute_layout(fig);
    CHECK(L.panels[0].x.range == Range{2, 10.5});  // 10 + 5 % of 10
    // Bars stick to 0; x spans the bar edges 0.6 .. 3.4 plus 5 %.
    CHECK(L.panels[1].y.range.lo == 0);
    CHECK(L.panels[1].y.range.hi == Approx(4.2));
    CHECK(L.panels[1].x.range.lo == Approx(0.6 - 0.14));
    CHECK(L.panels[2].y.range == Range{1e-3, 10});
    CHECK(L.panels[2].y.major == std::vector<double>{1e-3, 1e-2, 0.1, 1, 10});
    CHECK(L.panels[2].y.labels[0] == "10<span rise='3.60pt' size='smaller'>\u22123</span>");
    CHECK(L.panels[2].y.minor.size() == 4 * 8);  // 2..9 in each of four decades
    // Data to figure points: the box corners.
    const PanelLayout& pl = L.panels[2];
    const Point lo = pl.to_figure(pl.x.range.lo, 1e-3), hi = pl.to_figure(pl.x.range.hi, 10);
    CHECK(lo.x == Approx(pl.box.x));
    CHECK(lo.y == Approx(pl.box.bottom()));
    CHECK(hi.x == Approx(pl.box.right()));
    CHECK(hi.y == Approx(pl.box.y));
    CHECK(pl.to_figure(1, 0.1).y == Approx(pl.box.y + 0.5 * pl.box.h));  // the middle decade
}

TEST_CASE("an outside legend gets room beside the box", "[layout]") {
    Figure fig = one_panel();
    fig.panel(0, 0).line({0, 1}, {1, 0}, "a rather long legend label");
    const Rect inside = compute_layout(fig).panels[0].box;
    fig.panel(0, 0).legend.position = LegendPos::outside_right;
    const FigureLayout L = compute_layout(fig);
    const PanelLayout& pl = L.panels[0];
    CHECK(pl.box.right() < inside.right() - 50);
    CHECK(pl.legend.x >= pl.box.right());
    check_inside_figure(L);
}

TEST_CASE("the best legend position avoids the data", "[layout]") {
    // A line across the top, 0.08 below the upper edge (about 17 pt into a 223 pt box,
    // through any legend placed at the top): the legend goes lower.
    Figure fig = one_panel();
    Axes& ax = fig.panel(0, 0);
    ax.artists.clear();
    std::vector<double> x, y;
    for (int i = 0; i <= 100; ++i) {
        x.push_back(i / 100.0);
        y.push_back(0.97);
    }
    ax.line(x, y, "curve");
    ax.y.min = 0;
    ax.y.max = 1.05;
    const PanelLayout pl = compute_layout(fig).panels[0];
    CHECK(pl.legend.y > pl.box.y + pl.box.h / 2);
    // Fixed positions are honoured.
    ax.legend.position = LegendPos::upper_left;
    const PanelLayout ul = compute_layout(fig).panels[0];
    CHECK(ul.legend.x == Approx(ul.box.x + fig.style.legend.inset));
    CHECK(ul.legend.y == Approx(ul.box.y + fig.style.legend.inset));
}

TEST_CASE("an invisible panel leaves its cell empty and takes no decoration", "[layout]") {
    Figure fig(2, 2, 6, 4);
    for (auto& p : fig.panels) p.line({0, 1}, {0, 1});
    fig.panel(1, 1).visible = false;
    fig.panel(1, 1).y.label = "a label that would need room";
    const FigureLayout L = compute_layout(fig);
    CHECK_FALSE(L.panels[3].visible);
    CHECK(L.panels[3].extent.empty());
    CHECK(L.panels[3].y_label.empty());
    // The box keeps its grid cell.
    CHECK(L.panels[3].box.x == Approx(L.panels[1].box.x));
    CHECK(L.panels[3].box.y == Approx(L.panels[2].box.y));
    check_no_overlaps(L);
}

TEST_CASE("a caption sits below every panel and takes room from the boxes", "[layout]") {
    Figure fig = one_panel();
    fig.panel(0, 0).x.label = "time";
    const FigureLayout plain = compute_layout(fig);
    for (int i = 0; i < 12; ++i) fig.caption += "Spectral lines against numerical dots. ";
    const FigureLayout captioned = compute_layout(fig);
    check_inside_figure(captioned);
    REQUIRE_FALSE(captioned.caption.empty());
    CHECK(captioned.panels[0].extent.bottom() <= captioned.caption.y);
    CHECK_FALSE(captioned.panels[0].extent.overlaps(captioned.caption));
    // The long caption wraps to the figure's width and so needs more than one line.
    CHECK(captioned.caption.w <= captioned.width);
    CHECK(captioned.panels[0].box.h < plain.panels[0].box.h - captioned.caption.h);
}

namespace {

bool same(const Rect& a, const Rect& b) {
    return a.x == b.x && a.y == b.y && a.w == b.w && a.h == b.h;
}

// One undecorated 4 × 3 in panel with 12 pt outer padding: its cell is {12, 12, 264, 192}.
Figure bare_view() {
    Figure fig(1, 1, 4, 3);
    fig.style.layout.outer_pad = 12;
    fig.panel(0, 0).decorations = false;
    return fig;
}

}  // namespace

TEST_CASE("fit_aspect: the largest box of the aspect, centred in the cell", "[layout]") {
    CHECK(same(fit_aspect({10, 20, 300, 100}, 2), {60, 20, 200, 100}));    // too wide: narrower
    CHECK(same(fit_aspect({10, 20, 100, 300}, 0.5), {10, 70, 100, 200}));  // too tall: lower
    CHECK(same(fit_aspect({10, 20, 300, 150}, 2), {10, 20, 300, 150}));    // exact already
}

TEST_CASE("box_aspect shrinks the box and centres it in its cell", "[layout]") {
    Figure fig = bare_view();
    CHECK(same(compute_layout(fig).panels[0].box, {12, 12, 264, 192}));
    fig.panel(0, 0).box_aspect = 1;
    CHECK(same(compute_layout(fig).panels[0].box, {48, 12, 192, 192}));
    fig.panel(0, 0).box_aspect = 4;
    CHECK(same(compute_layout(fig).panels[0].box, {12, 75, 264, 66}));
}

TEST_CASE("box_aspect in a grid: decorations follow the box, neighbours keep theirs", "[layout]") {
    Figure fig(1, 2, 8, 3);
    fig.panel(0, 0).decorations = false;
    fig.panel(0, 0).title = "3D view";
    fig.panel(0, 1).line({0, 1}, {0, 1});
    fig.panel(0, 1).y.label = "<i>ω</i>";
    const FigureLayout free = compute_layout(fig);
    fig.panel(0, 0).box_aspect = 0.8;
    const FigureLayout L = compute_layout(fig);
    const Rect cell = free.panels[0].box, box = L.panels[0].box;
    REQUIRE(cell.w > cell.h * 0.8);  // so the box gets narrower, keeping its height
    CHECK(box.w / box.h == Approx(0.8));
    CHECK(box.h == Approx(cell.h));
    CHECK(box.x + box.w / 2 == Approx(cell.x + cell.w / 2));
    CHECK(same(L.panels[1].box, free.panels[1].box));
    const Rect& title = L.panels[0].title;
    CHECK(title.x + title.w / 2 == Approx(box.x + box.w / 2));
    CHECK(title.bottom() == Approx(box.y - fig.style.axes.title_pad));
    check_inside_figure(L);
    check_no_overlaps(L);
}

TEST_CASE("pixel_box at a dpi: the box on whole pixels at that resolution", "[layout]") {
    const FigureLayout L = compute_layout(bare_view());  // 150 dpi
    CHECK(pixel_box(L, 0) == PixelBox{25, 25, 550, 400});
    CHECK(pixel_box(L, 0, 150) == PixelBox{25, 25, 550, 400});
    CHECK(pixel_box(L, 0, 300) == PixelBox{50, 50, 1100, 800});
    CHECK(pixel_box(L, 0, 100) ==
          PixelBox{17, 17, 366, 266});  // 16.7 → 17, 383.3 → 383, 283.3 → 283
}

TEST_CASE("an inset lies in its bounds of the panel's box, its tick labels inside them",
          "[plot][layout]") {
    Figure fig = one_panel();
    Axes& ax = fig.panel(0, 0);
    Inset in;
    in.bounds = {0.5, 0.55, 0.45, 0.4};
    in.axes.line({0, 0.5, 1}, {-3, 3, -3});
    ax.insets.push_back(in);
    const FigureLayout L = compute_layout(fig);
    check_inside_figure(L);
    const PanelLayout& pl = L.panels[0];
    REQUIRE(pl.insets.size() == 1);
    const PanelLayout& il = pl.insets[0];
    const Rect outer{pl.box.x + 0.5 * pl.box.w, pl.box.y + 0.05 * pl.box.h, 0.45 * pl.box.w,
                     0.4 * pl.box.h};
    CHECK(il.extent.x == Approx(outer.x));
    CHECK(il.extent.y == Approx(outer.y));
    CHECK(il.extent.w == Approx(outer.w));
    CHECK(il.extent.h == Approx(outer.h));
    CHECK(il.extent.contains(il.box));
    CHECK(il.box.w > 0.5 * outer.w);
    CHECK(il.box.h > 0.4 * outer.h);
    REQUIRE(!il.x.label_boxes.empty());
    REQUIRE(!il.y.label_boxes.empty());
    for (const Rect& r : il.x.label_boxes) CHECK(il.extent.contains(r.inflated(-0.01)));
    for (const Rect& r : il.y.label_boxes) CHECK(il.extent.contains(r.inflated(-0.01)));
    CHECK(il.y.range.lo <= -3);
    CHECK(il.y.range.hi >= 3);
    // Bounds outside the box are refused.
    fig.panel(0, 0).insets[0].bounds = {0.7, 0.1, 0.5, 0.3};
    CHECK_THROWS_AS(validate(fig), Error);
}
