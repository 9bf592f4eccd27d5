// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The one exception type of the plot layer.
#include <stdexcept>

namespace quartic::plot {

// Thrown for bad figure data (mismatched lengths, empty grids, invalid markup, an
// unusable size) and for unknown style keys. The message names the function and the
// offending value, e.g. "plot::parse_color: bad colour \"#12\"".
class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace quartic::plot
