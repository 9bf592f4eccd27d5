// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Style sheets (templates/README.md): a YAML file of `group: {key: value}` entries and a
// `cycle` list, applied over the paper style (plot::Style's defaults).
#include <filesystem>

#include "plot/style.hpp"

namespace quartic::report {

// Reads the sheet and applies every key to the paper style. Throws InputError naming
// FILE:LINE:COL for unknown keys (with a did-you-mean), bad values, and a font family
// that fontconfig does not know (Pango would substitute another one silently).
plot::Style load_style(const std::filesystem::path& file);

}  // namespace quartic::report
