// SPDX-License-Identifier: BSD-3-Clause
#include "render3d/environment.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <string_view>

#include <unistd.h>

namespace quartic::render3d {
namespace {

// The prefixes of the variables Mesa 22's OSMesa, gallium, llvmpipe and NIR read.
constexpr std::array<std::string_view, 9> mesa_prefixes = {
    "MESA_", "GALLIUM_", "GALLIVM_", "LP_", "DRAW_", "NIR_", "TGSI_", "SOFTPIPE_", "LIBGL_"};

bool is_mesa_variable(std::string_view name) {
    if (name == "GALLIUM_DRIVER" || name == "LP_NUM_THREADS") return false;
    if (name == "ST_DEBUG") return true;
    return std::any_of(mesa_prefixes.begin(), mesa_prefixes.end(),
                       [&](std::string_view prefix) { return name.starts_with(prefix); });
}

}  // namespace

bool is_supported_gallium_driver(const std::string& value) { return value == "llvmpipe"; }

// Both run once, before any thread starts (cli/main.cpp, the Python module's import): the
// only writers of the environment in the process.
// NOLINTBEGIN(concurrency-mt-unsafe)
std::optional<std::string> sanitize_gallium_driver() {
    const char* value = std::getenv("GALLIUM_DRIVER");
    if (value == nullptr || is_supported_gallium_driver(value)) return std::nullopt;
    std::string replaced = value;
    ::setenv("GALLIUM_DRIVER", "llvmpipe", 1);
    return replaced;
}

std::vector<std::string> sanitize_environment() {
    std::vector<std::string> changed;
    for (char** entry = environ; *entry != nullptr; ++entry) {
        const std::string_view text(*entry);
        const std::string_view name = text.substr(0, text.find('='));
        if (is_mesa_variable(name)) changed.emplace_back(name);
    }
    for (const std::string& name : changed) ::unsetenv(name.c_str());
    if (sanitize_gallium_driver()) changed.emplace_back("GALLIUM_DRIVER");
    std::sort(changed.begin(), changed.end());
    return changed;
}
// NOLINTEND(concurrency-mt-unsafe)

}  // namespace quartic::render3d
