// SPDX-License-Identifier: BSD-3-Clause
#include "report/kinds/wick/spec.hpp"

namespace quartic::report {

const KeyTable<WickSpec>& WickSpec::keys() {
    static const KeyTable<WickSpec> table{
        {"t_range", &WickSpec::t_range, Bounds::any(), "the time axis"},
        {"y_range", &WickSpec::y_range, Bounds::any(), "the displacement axis"},
        {"energy", &WickSpec::energy, Bounds::above_up_to(0, 1e6),
         "the real-time amplitude² ε; the imaginary-time bounce uses -ε, the transit +ε"},
        {"samples", &WickSpec::samples, detail::samples_bounds, "points per curve"},
        {"markers", &WickSpec::markers, detail::markers_bounds, "dots per curve"},
    };
    return table;
}

void read_spec(MapReader& top, WickSpec& spec) { read_keys(top, WickSpec::keys(), spec); }

// Closed forms only.
Work work(const WickSpec&, const FigureSettings&) { return {}; }

}  // namespace quartic::report
