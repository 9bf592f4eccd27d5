// SPDX-License-Identifier: BSD-3-Clause
#include "report/layout_warnings.hpp"

#include <fmt/format.h>

#include "plot/layout.hpp"
#include "plot/layout_check.hpp"

namespace quartic::report {

std::vector<std::string> layout_warnings(const Rendered& r) {
    plot::LayoutCheckOptions options;
    options.accepted = r.experiment.figure.layout_accept;
    const plot::Figure& fig = r.built.figure;
    std::vector<std::string> lines;
    for (const plot::LayoutWarning& w : plot::check_layout(fig, plot::compute_layout(fig), options))
        lines.push_back(fmt::format("{}: {}", r.experiment.file.string(), w.message()));
    return lines;
}

}  // namespace quartic::report
