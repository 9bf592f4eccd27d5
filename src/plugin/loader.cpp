// SPDX-License-Identifier: BSD-3-Clause
#include "plugin/loader.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <mutex>

#include <fmt/format.h>

// QUARTIC_MODULE_DIR_FROM_BIN and QUARTIC_BUILD_TREE come from src/plugin/CMakeLists.txt.

namespace quartic::plugin {
namespace {

namespace fs = std::filesystem;

fs::path executable_directory() {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    return ec ? fs::path() : exe.parent_path();
}

// Whether `path` lies in the directory `root`, both canonical (as /proc/self/exe and
// CMake's REAL_PATH give them): compared by name, so that an installed program never
// even looks at the build tree.
bool is_within(const fs::path& path, const fs::path& root) {
    if (root.empty()) return false;
    auto [end_of_root, unused] = std::mismatch(root.begin(), root.end(), path.begin(), path.end());
    return end_of_root == root.end();
}

struct Home {
    fs::path directory, modules;  // empty directory: the executable's
};

std::mutex home_mutex;
Home home;  // set_home's, guarded by home_mutex

}  // namespace

void set_home(const fs::path& directory, const fs::path& modules) {
    std::lock_guard lock(home_mutex);
    home = {directory, modules};
}

std::vector<std::string> candidates(const ModuleSpec& spec) {
    // Absolute: the loader would search the library path for a name without '/', not
    // the current directory where it was checked.
    // The environment is settled before any thread starts (docs/design.md §1, "The
    // environment"): reading it here races with no writer.
    const char* override_path = std::getenv(spec.env_var);  // NOLINT(concurrency-mt-unsafe)
    if (override_path != nullptr && *override_path != '\0')
        return {fs::absolute(override_path).lexically_normal()};
    Home h;
    {
        std::lock_guard lock(home_mutex);
        h = home;
    }
    if (h.directory.empty()) h = {executable_directory(), QUARTIC_MODULE_DIR_FROM_BIN};
    std::vector<std::string> paths;
    if (!h.directory.empty())
        paths.push_back((h.directory / h.modules / spec.file_name).lexically_normal());
    if (*spec.build_path != '\0' && !h.directory.empty() &&
        is_within(h.directory, QUARTIC_BUILD_TREE))
        paths.push_back(spec.build_path);
    return paths;
}

namespace detail {

Opened open_first(const ModuleSpec& spec, Call call, std::string& failure) {
    std::string why;
    for (const std::string& candidate : candidates(spec)) {
        if (!fs::exists(candidate)) {
            why += "\n  " + candidate + ": no such file";
            continue;
        }
        void* handle = ::dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (handle == nullptr) {
            const char* reason = ::dlerror();  // NOLINT(concurrency-mt-unsafe): under the load lock
            why += "\n  " + candidate + ": " + (reason ? reason : "cannot be loaded");
            continue;
        }
        void* factory = ::dlsym(handle, spec.factory_symbol);
        if (const void* table = factory ? call(factory, spec.version) : nullptr)
            return {table, candidate};  // never closed: modules keep process-wide state
        why += "\n  " + candidate + ": " +
               (factory ? fmt::format("not a {} of ABI version {}", spec.file_name, spec.version)
                        : fmt::format("no factory {}", spec.factory_symbol));
        ::dlclose(handle);
    }
    failure =
        fmt::format("{}: cannot load the {} {} (set {} to its path){}; tried:{}", spec.layer,
                    spec.what, spec.file_name, spec.env_var,
                    *spec.missing == '\0' ? std::string()
                                          : fmt::format(": this build has none ({})", spec.missing),
                    why);
    return {};
}

}  // namespace detail

}  // namespace quartic::plugin
