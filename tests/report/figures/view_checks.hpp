// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Checks shared by the tests of figures with 3D views (kinds attitude, polhodes,
// spectral_landscape): the camera a figure's JSON reports, its labels against the
// camera's projection of their 3D anchors in the laid-out figure, and reruns byte for
// byte.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "figure_checks.hpp"
#include "plot/layout.hpp"
#include "render3d/camera.hpp"
#include "report/figures/view3d.hpp"
#include "report/json.hpp"
#include "spacecraft_checks.hpp"

namespace quartic::report::test {

inline std::vector<double> numbers_of(const Json& j) {
    std::vector<double> v;
    for (const Json& x : items(j)) v.push_back(number(x));
    return v;
}

// {eye, target, up, fov_y_degrees} as the JSON gives them.
inline render3d::Camera camera_of(const Json& view) {
    render3d::Camera c;
    const auto eye = numbers_of(member(view, "eye")), target = numbers_of(member(view, "target")),
               up = numbers_of(member(view, "up"));
    c.eye = {eye[0], eye[1], eye[2]};
    c.target = {target[0], target[1], target[2]};
    c.up = {up[0], up[1], up[2]};
    c.fov_y_degrees = number(view, "fov_y_degrees");
    return c;
}

// Panel `panel` of the figure (row 0) shows `labels` ([{markup, anchor, chars}]): each
// Text artist within 2 px of where the camera projects its anchor in the panel's pixel
// box at the figure's dpi, and no two label boxes overlapping at the laid-out size.
// Returns the number of labels.
inline std::size_t check_view_labels(const plot::Figure& fig, std::size_t panel,
                                     const render3d::Camera& cam, double aspect,
                                     const Json& labels) {
    const plot::FigureLayout layout = plot::compute_layout(fig);
    const plot::PixelBox px = plot::pixel_box(layout, panel);
    const auto texts = artists_of<plot::Text>(fig.panels.at(panel));
    const auto& list = items(labels);
    REQUIRE(texts.size() == list.size());
    std::vector<detail::LabelBox> boxes;
    for (std::size_t k = 0; k < texts.size(); ++k) {
        INFO(texts[k]->markup);
        CHECK(texts[k]->markup == text(list[k], "markup"));
        const auto a = numbers_of(member(list[k], "anchor"));
        const render3d::ImagePoint q =
            render3d::project(cam, px.width, px.height, {a[0], a[1], a[2]});
        REQUIRE(q.in_view);
        const double x = texts[k]->x * px.width, y = (1 - texts[k]->y) * px.height;
        CHECK(std::hypot(x - q.x, y - q.y) <= 2);
        const detail::AnchoredLabel l{texts[k]->markup, {}, {}, int(number(list[k], "chars"))};
        boxes.push_back(detail::label_box(l, texts[k]->x, texts[k]->y, aspect,
                                          layout.panels.at(panel).box.h,
                                          fig.style.font.annotation));
    }
    for (std::size_t i = 0; i < boxes.size(); ++i)
        for (std::size_t k = i + 1; k < boxes.size(); ++k)
            CHECK_FALSE(detail::overlap(boxes[i], boxes[k]));
    return texts.size();
}

// Built twice, the experiment gives the same JSON, PNG and PDF bytes.
inline void check_rebuilt_bytes(const Experiment& e) {
    const auto one = build(e), two = build(e);
    CHECK(dump(one.b.data) == dump(two.b.data));
    CHECK(plot::render_png_bytes(one.b.figure) == plot::render_png_bytes(two.b.figure));
    CHECK(plot::render_pdf_bytes(one.b.figure) == plot::render_pdf_bytes(two.b.figure));
}

}  // namespace quartic::report::test
