// SPDX-License-Identifier: BSD-3-Clause
#include "plot/environment.hpp"

#include <cstdlib>
#include <string_view>

#include <glib.h>
#include <sys/stat.h>

namespace quartic::plot {
namespace {

bool is_fontconfig_backend(std::string_view value) {
    return value.empty() || value == "fc" || value == "fontconfig";
}

// An absolute name that exists and is not a regular file: a device, a FIFO, a directory.
// fontconfig looks a relative name up in its own directories.
bool names_irregular_file(const char* path) {
    if (path[0] != '/') return false;
    struct stat st {};
    return ::stat(path, &st) == 0 && !S_ISREG(st.st_mode);
}

}  // namespace

// Runs once, before any thread starts (cli/main.cpp, the Python module's import).
// NOLINTBEGIN(concurrency-mt-unsafe)
std::vector<std::string> sanitize_environment() {
    std::vector<std::string> changed;
    if (const char* backend = std::getenv("PANGOCAIRO_BACKEND");
        backend != nullptr && !is_fontconfig_backend(backend)) {
        ::unsetenv("PANGOCAIRO_BACKEND");
        changed.emplace_back("PANGOCAIRO_BACKEND");
    }
    if (const char* file = std::getenv("FONTCONFIG_FILE");
        file != nullptr && names_irregular_file(file)) {
        ::unsetenv("FONTCONFIG_FILE");
        changed.emplace_back("FONTCONFIG_FILE");
    }
    // GLib read G_DEBUG when it was loaded, before main: fatal-warnings and
    // fatal-criticals (and "all") are undone here, errors stay fatal.
    const GLogLevelFlags fatal = g_log_set_always_fatal(GLogLevelFlags(G_LOG_FATAL_MASK));
    if ((fatal & (G_LOG_LEVEL_WARNING | G_LOG_LEVEL_CRITICAL)) != 0)
        changed.emplace_back("G_DEBUG");
    return changed;
}
// NOLINTEND(concurrency-mt-unsafe)

}  // namespace quartic::plot
