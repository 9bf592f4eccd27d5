// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The figure of an experiment: each kind computes its result from the validated spec,
// then draws it in the given style and makes its data and metrics from it (kinds/kind.hpp).
#include "plot/style.hpp"
#include "report/experiment.hpp"
#include "report/figures/built_figure.hpp"

namespace quartic::report {

// Dispatches on e.spec.
BuiltFigure build_figure(const Experiment& e, const plot::Style& style);

}  // namespace quartic::report
