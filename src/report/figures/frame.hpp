// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The figure frame an experiment asks for, and the grid of its panels.
#include "plot/figure.hpp"
#include "plot/style.hpp"
#include "report/experiment.hpp"

namespace quartic::report::detail {

// The figure of an experiment: its size, dpi (also the resolution of its 3D views in a
// PDF, the PNG's), style, and its title above the panels.
// Panels past `used` (of rows × cols) are hidden.
plot::Figure make_figure(const Experiment& e, const plot::Style& style, int rows, int cols,
                         int used);

// Rows and columns of a grid of n panels, at most `columns` wide.
struct Grid {
    int rows = 1;
    int cols = 1;
};
Grid grid_for(int n, int columns);

}  // namespace quartic::report::detail
