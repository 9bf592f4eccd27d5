// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Where a Text artist goes: shared by the renderer, which draws it, and the layout check,
// which needs its box. Internal to src/plot.
#include <optional>

#include "plot/detail/text.hpp"
#include "plot/figure.hpp"
#include "plot/layout.hpp"

namespace quartic::plot::detail {

struct AnnotationPlacement {
    Point anchor;           // the text's (x, y) in figure points
    double dx = 0, dy = 0;  // the logical top-left corner relative to the anchor, before rotation
    TextSize size;
};

// Nullopt when nothing is drawn (no markup, or an anchor that is not finite).
std::optional<AnnotationPlacement> place_annotation(const Text& t, const PanelLayout& pl,
                                                    TextSize size);

// The axis-aligned box of the placed text turned by `rotation_deg` about its anchor.
Rect annotation_box(const AnnotationPlacement& p, double rotation_deg);

}  // namespace quartic::plot::detail
