// SPDX-License-Identifier: BSD-3-Clause
// The layout check: each rule fires on a small made-up figure with that one fault and
// stays silent on a clean one; an accepted fault is not reported.
#include <catch2/catch.hpp>

#include "demo_figure.hpp"
#include "plot/layout.hpp"
#include "plot/layout_check.hpp"

using namespace quartic::plot;

namespace {

// y = x across the box, a title, both axis labels, a legend in the empty corner.
Figure clean() {
    Figure fig(1, 1, 5, 3.5);
    Axes& ax = fig.panel(0, 0);
    ax.title = "A <i>clean</i> panel";
    ax.x.label = "<i>t</i>";
    ax.y.label = "<i>q</i>";
    ax.line({0, 0.25, 0.5, 0.75, 1}, {0, 0.25, 0.5, 0.75, 1}, "q = t");
    ax.legend.position = LegendPos::lower_right;
    return fig;
}

std::vector<LayoutWarning> check(const Figure& fig, const LayoutCheckOptions& o = {}) {
    return check_layout(fig, compute_layout(fig), o);
}

std::vector<std::string> messages(const std::vector<LayoutWarning>& ws) {
    std::vector<std::string> out;
    for (const LayoutWarning& w : ws) out.push_back(w.message());
    return out;
}

}  // namespace

TEST_CASE("layout check: a clean figure gives no warning") {
    CHECK(messages(check(clean())).empty());
}

TEST_CASE("layout check: two texts that overlap") {
    Figure fig = clean();
    fig.panel(0, 0).text(0.1, 0.9, "first note", Coords::axes).valign = VAlign::top;
    fig.panel(0, 0).text(0.12, 0.9, "second", Coords::axes).valign = VAlign::top;
    const auto ws = check(fig);
    REQUIRE(ws.size() == 1);
    CHECK(ws[0].rule == LayoutRule::overlap);
    CHECK(ws[0].message() == "panel 1: 'first note' overlaps 'second'");
}

TEST_CASE("layout check: a text across a curve, and the same text beside it") {
    Figure fig = clean();
    Text& note = fig.panel(0, 0).text(0.5, 0.5, "on the line");
    note.halign = HAlign::center;
    note.valign = VAlign::center;
    auto ws = check(fig);
    REQUIRE(ws.size() == 1);
    CHECK(ws[0].rule == LayoutRule::on_data);
    CHECK(ws[0].message() == "panel 1: 'on the line' crosses the data");

    // Well above the line, in the empty upper-left corner.
    Text& moved = std::get<Text>(fig.panel(0, 0).artists.back());
    moved.x = 0.02, moved.y = 0.98, moved.markup = "beside the line";
    moved.halign = HAlign::left, moved.valign = VAlign::top;
    CHECK(messages(check(fig)).empty());
}

TEST_CASE("layout check: a marker or a reference line under a text") {
    Figure fig = clean();
    fig.panel(0, 0).markers({0.1}, {0.9});
    Text& note = fig.panel(0, 0).text(0.1, 0.9, "marked");
    note.halign = HAlign::center;
    note.valign = VAlign::center;
    CHECK(check(fig).size() == 1);

    Figure ref = clean();
    ref.panel(0, 0).hline(0.9);
    ref.panel(0, 0).text(0.02, 0.9, "ref", Coords::data).valign = VAlign::center;
    const auto ws = check(ref);
    REQUIRE(ws.size() == 1);
    CHECK(ws[0].rule == LayoutRule::on_data);
}

TEST_CASE("layout check: a text that leaves the figure") {
    Figure fig = clean();
    fig.panel(0, 0).text(1.6, 0.5, "far right", Coords::axes);
    const auto ws = check(fig);
    REQUIRE(ws.size() == 1);
    CHECK(ws[0].rule == LayoutRule::off_canvas);
    CHECK(ws[0].message() == "panel 1: 'far right' leaves the figure");
}

TEST_CASE("layout check: a panel whose data fill a corner of fixed axes") {
    Figure fig = clean();
    fig.panel(0, 0).x.min = 0, fig.panel(0, 0).x.max = 10;
    fig.panel(0, 0).y.min = 0, fig.panel(0, 0).y.max = 10;
    fig.panel(0, 0).legend.show = false;
    const auto ws = check(fig);
    REQUIRE(ws.size() == 1);
    CHECK(ws[0].rule == LayoutRule::sparse);
    CHECK(ws[0].message() == "panel 1: 'A clean panel': the data fill 1% of the axes box");
}

TEST_CASE("layout check: an accepted fault is not reported, another still is") {
    Figure fig = clean();
    Text& note = fig.panel(0, 0).text(0.5, 0.5, "on the line");
    note.halign = HAlign::center;
    note.valign = VAlign::center;
    fig.panel(0, 0).text(1.6, 0.5, "far right", Coords::axes);
    LayoutCheckOptions o;
    o.accepted.push_back({LayoutRule::on_data, "on the line"});
    const auto ws = check(fig, o);
    REQUIRE(ws.size() == 1);
    CHECK(ws[0].rule == LayoutRule::off_canvas);
}

TEST_CASE("layout check: a rotated text is checked by its turned box") {
    Figure fig = clean();
    // Vertical text at the right edge, running down out of the figure's bottom.
    Text& t = fig.panel(0, 0).text(0.98, 0.05, "a long vertical note that runs off", Coords::axes);
    t.rotation = -90;
    t.valign = VAlign::top;
    const auto ws = check(fig);
    REQUIRE_FALSE(ws.empty());
    CHECK(ws.back().rule == LayoutRule::off_canvas);
}

TEST_CASE("layout check: the demo figures: the one legend laid over a curve") {
    CHECK(messages(check(demo::image_panels())).empty());
    // two_rows' first legend sits on ω₁ (lower centre): a real fault of the demo.
    CHECK(messages(check(demo::two_rows())) ==
          std::vector<std::string>{"panel 1: 'legend' crosses the data"});
}

TEST_CASE("layout check: rules by name") {
    for (LayoutRule r :
         {LayoutRule::overlap, LayoutRule::on_data, LayoutRule::off_canvas, LayoutRule::sparse})
        CHECK(rule_named(rule_name(r)) == r);
    CHECK_FALSE(rule_named("nearby"));
}

TEST_CASE("layout check: a framed legend over a reference line, a flat line, a legend panel") {
    Figure fig = clean();
    fig.panel(0, 0).vline(0.9);  // runs under the lower-right legend
    fig.panel(0, 0).hline(0.5);
    CHECK(messages(check(fig)).empty());

    Figure flat = clean();
    flat.panel(0, 0).artists.clear();
    flat.panel(0, 0).line({0, 1}, {0, 0});  // V(q) = 0: one value cannot fill the y axis
    CHECK(messages(check(flat)).empty());

    Figure legend_only = clean();
    legend_only.panel(0, 0).artists.clear();
    legend_only.panel(0, 0).line({NAN}, {NAN}, "an entry");
    legend_only.panel(0, 0).decorations = false;
    CHECK(messages(check(legend_only)).empty());
}

TEST_CASE("layout check: an inset is an opaque box over its panel") {
    Figure fig = clean();
    Inset in;
    in.bounds = {0.05, 0.55, 0.4, 0.4};  // upper left, clear of y = x
    in.axes.line({0, 1}, {1, 0});
    fig.panel(0, 0).insets.push_back(in);
    CHECK(messages(check(fig)).empty());

    // Over the curve, and over a note.
    fig.panel(0, 0).insets[0].bounds = {0.3, 0.3, 0.4, 0.4};
    Text& note = fig.panel(0, 0).text(0.5, 0.9, "a note", Coords::axes);
    note.halign = HAlign::center;
    note.valign = VAlign::top;
    fig.panel(0, 0).insets[0].bounds = {0.3, 0.3, 0.4, 0.65};
    CHECK(messages(check(fig)) == std::vector<std::string>{"panel 1: 'inset' overlaps 'a note'",
                                                           "panel 1: 'inset' crosses the data"});
}
