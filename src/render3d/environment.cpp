#include "render3d/environment.hpp"

#include <cstdlib>

namespace quartic::render3d {

bool is_supported_gallium_driver(const std::string& value) {
    return value == "llvmpipe" || value == "softpipe";
}

std::optional<std::string> sanitize_gallium_driver() {
    const char* value = std::getenv("GALLIUM_DRIVER");
    if (value == nullptr || is_supported_gallium_driver(value)) return std::nullopt;
    std::string replaced = value;
    ::setenv("GALLIUM_DRIVER", "llvmpipe", 1);
    return replaced;
}

}  // namespace quartic::render3d
