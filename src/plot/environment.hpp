// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Making the process environment safe for Pango, fontconfig and GLib before the first
// text is laid out (docs/design.md §1, "The environment"): values that hang the process
// or turn a library's warning into a crash are removed.
#include <string>
#include <vector>

namespace quartic::plot {

// Unsets PANGOCAIRO_BACKEND unless it names fontconfig ("fc", "fontconfig"; Pango loops
// forever, warning, on any other value); unsets FONTCONFIG_FILE when it is an absolute
// name of something other than a regular file (fontconfig reads /dev/zero or a FIFO
// forever); undoes G_DEBUG's fatal-warnings and fatal-criticals (a library's warning
// would kill the process; GLib read them when it was loaded, so this resets its mask).
// Returns the names changed. Not thread-safe (setenv, unsetenv): call it
// once, before any thread starts, as main and the Python module's import do.
std::vector<std::string> sanitize_environment();

}  // namespace quartic::plot
