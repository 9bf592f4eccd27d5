#pragma once
// Making the process environment safe for Mesa before the first context.
#include <optional>
#include <string>

namespace quartic::render3d::detail {

// True for the GALLIUM_DRIVER values OSMesa handles here (llvmpipe, softpipe).
bool is_supported_gallium_driver(const std::string& value);

// Sets GALLIUM_DRIVER=llvmpipe if it holds any other value; returns the value replaced,
// if any. Leaves an unset variable unset. Not thread-safe (setenv): the loader calls it
// under its lock before dlopen.
std::optional<std::string> sanitize_gallium_driver();

}  // namespace quartic::render3d::detail
