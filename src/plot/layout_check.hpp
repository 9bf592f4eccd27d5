// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The layout check (docs/design.md §3, "The layout check"): faults of a laid-out figure
// that a reader sees and no number shows. Four rules:
//   overlap      two texts overlap (titles, axis and tick labels, legends, annotations);
//   on_data      a text or legend crosses a drawn line, reference line or marker by more
//                than `margin` points;
//   off_canvas   a text or legend leaves the figure;
//   sparse       the data of a 2D panel fill less than `min_fill` of its axes box.
// The check knows nothing of files or kinds; the report layer names the file and reads
// the accepted exceptions from the experiment.
#include <optional>
#include <string>
#include <vector>

#include "plot/figure.hpp"
#include "plot/layout.hpp"
#include "plot/layout_rule.hpp"

namespace quartic::plot {

struct LayoutWarning {
    LayoutRule rule = LayoutRule::overlap;
    int panel = -1;     // the panel's index in Figure::panels; -1 for the figure's own texts
    std::string item;   // the text concerned, as plain text ("legend" for a legend)
    std::string other;  // the other text of an overlap

    // "panel 2: 'ε = ½' overlaps 'separatrix'" (panel numbers from 1; "figure: ..." for
    // the suptitle and caption).
    std::string message() const;
};

struct LayoutCheckOptions {
    double margin = 1.5;    // points a line may run into a text's box
    double min_fill = 0.2;  // the share of the axes box the data of a 2D panel must span
    std::vector<LayoutAcceptance> accepted;
};

// The warnings of fig laid out as `layout` (compute_layout(fig)), panel by panel, in a
// fixed order. Throws Error for markup Pango rejects (validate first).
std::vector<LayoutWarning> check_layout(const Figure& fig, const FigureLayout& layout,
                                        const LayoutCheckOptions& options = {});

}  // namespace quartic::plot
