// SPDX-License-Identifier: BSD-3-Clause
#include <catch2/catch.hpp>

#include <cmath>

#include "plot/error.hpp"
#include "plot/figure.hpp"

using namespace quartic::plot;

TEST_CASE("artists without a colour take the cycle in turn", "[figure]") {
    Style st;
    Axes ax;
    ax.line({0, 1}, {0, 1});                        // cycle[0]
    ax.line({0, 1}, {1, 0}).color = rgb(0x123456);  // own colour, does not advance
    ax.text(0, 0, "a");                             // takes no colour
    ax.markers({0}, {0});                           // cycle[1]
    ax.bars({0}, {1}, 0.5);                         // cycle[2]
    CHECK(artist_color(ax, 0, st) == st.cycle[0]);
    CHECK(artist_color(ax, 1, st) == rgb(0x123456));
    CHECK(artist_color(ax, 3, st) == st.cycle[1]);
    CHECK(artist_color(ax, 4, st) == st.cycle[2]);
    CHECK(artist_color(ax, 2, st) == st.text);  // text without a colour
    st.cycle = {rgb(0xff0000), rgb(0x00ff00)};
    CHECK(artist_color(ax, 4, st) == rgb(0xff0000));  // wraps around
}

TEST_CASE("legend entries merge artists sharing a label, in order", "[figure]") {
    Axes ax;
    ax.line({0, 1}, {0, 1}, "spectral");
    ax.markers({0, 1}, {0, 1}, "RK4");
    ax.area({0, 1}, {0, 1});  // no label: no entry
    ax.markers({0, 1}, {0, 1}, "spectral");
    const auto entries = legend_entries(ax);
    REQUIRE(entries.size() == 2);
    CHECK(entries[0].label == "spectral");
    CHECK(entries[0].artists == std::vector<std::size_t>{0, 3});
    CHECK(entries[1].label == "RK4");
    CHECK(entries[1].artists == std::vector<std::size_t>{1});
}

TEST_CASE("images take no cycle colour, a label gives them a legend entry", "[figure]") {
    Style st;
    Axes ax;
    ax.image(Raster(2, 2)).label = "photo";
    ax.image_source([](int w, int h) { return Raster(w, h); }, "3D view").swatch = rgb(0xff8800);
    ax.image_source([](int w, int h) { return Raster(w, h); });  // no label: no entry
    ax.line({0, 1}, {0, 1}, "curve");
    CHECK(artist_color(ax, 0, st) == st.text);  // no swatch colour
    CHECK(artist_color(ax, 1, st) == rgb(0xff8800));
    CHECK(artist_color(ax, 3, st) == st.cycle[0]);  // the images did not advance the cycle
    const auto entries = legend_entries(ax);
    REQUIRE(entries.size() == 3);
    CHECK(entries[0].label == "photo");
    CHECK(entries[1].label == "3D view");
    CHECK(entries[1].artists == std::vector<std::size_t>{1});
    CHECK(entries[2].label == "curve");
}

TEST_CASE("a figure is a row-major grid of panels", "[figure]") {
    Figure fig(2, 3, 9, 5);
    CHECK(fig.panels.size() == 6);
    fig.panel(1, 2).title = "last";
    CHECK(fig.panels[5].title == "last");
    CHECK_THROWS_AS(fig.panel(2, 0), Error);
    CHECK_THROWS_AS(Figure(0, 1, 5, 5), Error);
    CHECK_NOTHROW(validate(fig));
}

TEST_CASE("validate names the panel and the problem", "[figure]") {
    Figure fig(1, 2, 6, 3);
    fig.panel(0, 1).line({0, 1, 2}, {0, 1});
    CHECK_THROWS_WITH(validate(fig),
                      Catch::Contains("panel 1") && Catch::Contains("x has 3 values, y has 2"));

    Figure m(1, 1, 6, 3);
    m.panel(0, 0).title = "<i>ε = 0.5";
    CHECK_THROWS_WITH(validate(m), Catch::Contains("title") && Catch::Contains("invalid markup"));

    Figure l(1, 1, 6, 3);
    l.panel(0, 0).y.scale = Scale::log;
    l.panel(0, 0).y.min = 0;
    CHECK_THROWS_WITH(validate(l), Catch::Contains("log axis"));

    Figure t(1, 1, 6, 3);
    t.panel(0, 0).x.ticks = {0, 1};
    t.panel(0, 0).x.tick_labels = {"zero"};
    CHECK_THROWS_WITH(validate(t), Catch::Contains("1 tick labels for 2 ticks"));

    Figure im(1, 1, 6, 3);
    Raster r(4, 4);
    r.pixels.pop_back();
    im.panel(0, 0).image(r);
    CHECK_THROWS_WITH(validate(im), Catch::Contains("image"));

    Figure src(1, 1, 6, 3);
    src.panel(0, 0).image_source({});
    CHECK_THROWS_WITH(validate(src),
                      Catch::Contains("image source") && Catch::Contains("no render function"));

    Figure aspect(1, 1, 6, 3);
    aspect.panel(0, 0).box_aspect = 0;
    CHECK_THROWS_WITH(validate(aspect),
                      Catch::Contains("panel 0") && Catch::Contains("box_aspect 0"));
    aspect.panel(0, 0).box_aspect = INFINITY;
    CHECK_THROWS_WITH(validate(aspect), Catch::Contains("box_aspect inf"));

    Figure print(1, 1, 6, 3);
    print.print_dpi = 0;
    CHECK_THROWS_WITH(validate(print), Catch::Contains("print_dpi 0"));
    print.print_dpi = 5000;  // 30000 pixels across
    CHECK_THROWS_WITH(validate(print), Catch::Contains("print_dpi"));

    Figure big(1, 1, 200, 3);
    CHECK_THROWS_WITH(validate(big), Catch::Contains("unusable size"));

    Figure grid(1, 2, 6, 3);
    grid.panels.pop_back();
    CHECK_THROWS_WITH(validate(grid), Catch::Contains("1 panels for a 1x2 grid"));
}
