#pragma once
// Finding and dlopen()ing the MP4 module once per process (the pattern of
// render3d/detail/module_loader.hpp).
#include "video/module_abi.h"

#include <string>
#include <vector>

namespace quartic::video::detail {

inline constexpr const char* module_file_name = "quartic_video_mp4.so";
inline constexpr const char* module_env_var = "QUARTIC_VIDEO_MODULE";

// Where to look, in order (plugin/loader.hpp): the environment override alone when set,
// else the installed place relative to the executable, then (for the build tree's
// programs) the build tree's copy.
std::vector<std::string> module_candidates();

struct LoadedModule {
    const qvid_api* api = nullptr;
    std::string path;
};

// Loads the module on the first call (thread-safe) and returns it thereafter; it stays
// loaded until exit. Throws ModuleError listing each path and why it failed; a later
// call tries again.
const LoadedModule& load_module();

}  // namespace quartic::video::detail
