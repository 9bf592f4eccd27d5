#pragma once
// Atomic file output: a reader never sees a half-written figure or report.
#include <string>
#include <string_view>

namespace quartic::plot {

// Writes `bytes` to a temporary file in the directory of `path`, flushes it, and renames
// it over `path`. Throws Error (with the path and the system's reason) on failure, and
// leaves no temporary file behind.
void write_file_atomic(const std::string& path, std::string_view bytes);

}  // namespace quartic::plot
