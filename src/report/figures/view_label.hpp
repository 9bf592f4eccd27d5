// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The labels of a 3D view (view3d.hpp places them), in a header of their own: a kind's
// result holds the labels its laid-out figure shows (kinds/kind.hpp, lay_out) without
// the figure model.
#include <string>

#include "plot/color.hpp"
#include "render3d/linalg.hpp"

namespace quartic::report::detail {

// A label drawn over a view: markup at axes fractions (0, 0 lower left to 1, 1 upper
// right of the view).
struct ViewLabel {
    std::string markup;
    plot::Color color;
    double x = 0, y = 0;
    render3d::Vec3 anchor{};  // anchored_labels: the 3D point projected to (x, y)
    int chars = 0;            // anchored_labels: as AnchoredLabel::chars
};

// A label to place at the projection of a 3D anchor, its box (for the overlap check) an
// estimate from its text: `chars` characters of 0.62 em, 1.2 em high.
struct AnchoredLabel {
    std::string markup;
    plot::Color color;
    render3d::Vec3 anchor;
    int chars = 1;
};

}  // namespace quartic::report::detail
