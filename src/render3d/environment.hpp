#pragma once
// Making the process environment safe for Mesa before the first context.
#include <optional>
#include <string>

namespace quartic::render3d {

// True for the GALLIUM_DRIVER values OSMesa handles here (llvmpipe, softpipe).
bool is_supported_gallium_driver(const std::string& value);

// Sets GALLIUM_DRIVER=llvmpipe if it holds any other value; returns the value replaced,
// if any. Leaves an unset variable unset. Not thread-safe (setenv): call it once, before
// any thread starts, as main and the Python module's import do (api/environment.hpp).
std::optional<std::string> sanitize_gallium_driver();

}  // namespace quartic::render3d
