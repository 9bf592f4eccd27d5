// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// kind: inertia_modulation, the pieces of the still (draw.cpp) that the animation
// (animation.cpp) draws the same way.
#include "plot/figure.hpp"
#include "report/kinds/inertia_modulation/spec.hpp"

namespace quartic::report::detail {

// Body axis 1, 2, 3 in Fig. 2's colours of the start's ranks (red, green, blue).
plot::Color axis_colour(int axis, const plot::Style& style);

// Each deployment of the row shaded over [lo, hi], the y range set to it.
void shade_deployments(plot::Axes& ax, const ModulationRow& row, double lo, double hi,
                       const plot::Style& style);

}  // namespace quartic::report::detail
