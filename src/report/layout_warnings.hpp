// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The layout check of a built figure, said against its experiment file
// (docs/design.md §3, "The layout check"): `FILE: panel P: 'label' overlaps 'label'`.
#include <string>
#include <vector>

#include "report/pipeline.hpp"

namespace quartic::report {

// One line per fault of r's figure that its `layout_accept` does not accept, in a fixed
// order.
std::vector<std::string> layout_warnings(const Rendered& r);

}  // namespace quartic::report
