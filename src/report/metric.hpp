// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A validation metric: what a kind measured against its reference (docs/design.md §3,
// "The report PDF").
#include <string>

namespace quartic::report {

// One line of the report's validation table: a measured disagreement against the
// tolerance the experiment states.
struct Metric {
    std::string name;      // what was compared, e.g. "(+1, −1), ε = −0.25: spectral − RK4"
    double value = 0;      // the measured maximum |difference| (or relative difference)
    double tolerance = 0;  // from the experiment (FigureSettings::tolerance)
    double energy_drift = 0;  // the RK4 reference's energy drift beside it (0 if none)
    bool passed() const { return value <= tolerance; }
};

}  // namespace quartic::report
