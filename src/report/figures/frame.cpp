// SPDX-License-Identifier: BSD-3-Clause
#include "report/figures/frame.hpp"

#include <algorithm>

#include "plot/markup.hpp"

namespace quartic::report::detail {

plot::Figure make_figure(const Experiment& e, const plot::Style& style, int rows, int cols,
                         int used) {
    plot::Figure fig(rows, cols, e.figure.width_in, e.figure.height_in);
    fig.dpi = e.figure.dpi;
    fig.print_dpi = fig.dpi;  // a PDF embeds the PNG's 3D views (view3d.hpp, draw_view)
    fig.style = style;
    fig.suptitle = plot::escape_markup(e.figure.title);
    for (std::size_t p = std::size_t(std::max(used, 0)); p < fig.panels.size(); ++p)
        fig.panels[p].visible = false;
    return fig;
}

Grid grid_for(int n, int columns) {
    const int cols = std::clamp(n, 1, std::max(columns, 1));
    return {(std::max(n, 1) + cols - 1) / cols, cols};
}

}  // namespace quartic::report::detail
