// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Making the process environment safe for Mesa before the first context
// (docs/design.md §1, "The environment"). Mesa reads its configuration from the
// environment, and many values crash it, hang it or change its pixels: an unknown
// GALLIUM_DRIVER, MESA_GLSL_VERSION_OVERRIDE below 330, MESA_EXTENSION_OVERRIDE,
// LP_NATIVE_VECTOR_WIDTH, DRAW_USE_LLVM=0 and GALLIUM_DDEBUG crash; GALLIUM_TRACE hangs;
// GALLIUM_OVERRIDE_CPU_CAPS changes the bytes. The renderer's configuration is therefore
// the program's own.
#include <optional>
#include <string>
#include <vector>

namespace quartic::render3d {

// True for the GALLIUM_DRIVER value the renderer uses (llvmpipe): softpipe has no
// multisampling, and every 3D panel is multisampled.
bool is_supported_gallium_driver(const std::string& value);

// Sets GALLIUM_DRIVER=llvmpipe if it holds any other value; returns the value replaced,
// if any. Leaves an unset variable unset (Mesa then picks llvmpipe).
std::optional<std::string> sanitize_gallium_driver();

// sanitize_gallium_driver, and removes every other variable of Mesa's (the names starting
// MESA_, GALLIUM_, GALLIVM_, LP_, DRAW_, NIR_, TGSI_, SOFTPIPE_ or LIBGL_, and ST_DEBUG) but
// LP_NUM_THREADS, llvmpipe's thread count, which changes no byte. Returns the names
// removed or replaced, sorted. Not thread-safe (setenv, unsetenv): call it once, before
// any thread starts, as main and the Python module's import do.
std::vector<std::string> sanitize_environment();

}  // namespace quartic::render3d
