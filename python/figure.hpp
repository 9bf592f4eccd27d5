// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// quartic.figure and quartic.Figure (docs/design.md §3, "The Python module"): an
// experiment's still figure in memory, api::Figure behind it.
#include <pybind11/pybind11.h>

namespace quartic::python {

void bind_figure(pybind11::module_& m);

}  // namespace quartic::python
