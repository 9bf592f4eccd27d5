#pragma once
// Finding and dlopen()ing the GL module once per process.
#include "render3d/module_abi.h"

#include <string>
#include <vector>

namespace quartic::render3d::detail {

inline constexpr const char* module_file_name = "quartic_render3d_gl.so";
inline constexpr const char* module_env_var = "QUARTIC_RENDER3D_MODULE";

// Where to look, in order (plugin/loader.hpp): the environment override alone when set,
// else the installed place relative to the executable, then (for the build tree's
// programs) the build tree's copy.
std::vector<std::string> module_candidates();

struct LoadedModule {
    const qr3d_api* api = nullptr;
    std::string path;
};

// Loads the module on the first call (thread-safe) and returns it thereafter; the
// module stays loaded until exit. Throws ModuleError listing each path and why it
// failed; a later call tries again.
const LoadedModule& load_module();

}  // namespace quartic::render3d::detail
