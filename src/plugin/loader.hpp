#pragma once
// Finding and dlopen()ing an optional module (render3d's GL module, video's MP4 module):
// code whose libraries cost start-up and memory is linked only into a module, loaded on
// first use. Knows nothing of what a module holds.
#include <filesystem>
#include <string>
#include <vector>

namespace quartic::plugin {

struct ModuleSpec {
    const char* file_name;       // "quartic_render3d_gl.so"
    const char* env_var;         // an override path, tried alone when set
    const char* build_path;      // the build tree's copy ("" for none)
    const char* factory_symbol;  // the one exported function, returning the module's table
};

// Where to look, in order (docs/design.md §1, "Installed files"): the environment override
// alone when set; else the installed place relative to the home, by default the
// executable's directory and EXE_DIR/../lib/quartic-report/ (the relative path from
// CMake's bindir to the module directory, compiled in); then the build tree's copy, but
// only for a home inside the build tree, so that an installed program never depends on
// the build it came from.
std::vector<std::string> candidates(const ModuleSpec& spec);

// Makes `directory` the home and `modules` the module directory relative to it: for a
// shared object that links this loader and is installed elsewhere than the executable
// (the Python module, in its own directory, loaded by python3). Call before the first
// module is loaded.
void set_home(const std::filesystem::path& directory, const std::filesystem::path& modules);

// Opens the first candidate whose factory's table `accept` takes (given the factory's
// address; it returns the table or nullptr with a reason); the module stays loaded.
// Returns nullptr when none does, `why` then listing each path and its reason.
using Accept = const void* (*)(void* factory, std::string& reason);
const void* open_first(const ModuleSpec& spec, Accept accept, std::string& path, std::string& why);

}  // namespace quartic::plugin
