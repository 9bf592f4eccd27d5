#include "plugin/loader.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>

namespace quartic::plugin {
namespace {

std::string executable_directory() {
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? std::string() : exe.parent_path().string();
}

}  // namespace

std::vector<std::string> candidates(const ModuleSpec& spec) {
    const char* override_path = std::getenv(spec.env_var);
    if (override_path != nullptr && *override_path != '\0') return {override_path};
    std::vector<std::string> paths;
    if (std::string dir = executable_directory(); !dir.empty())
        paths.push_back(dir + "/" + spec.file_name);
    if (std::string built = spec.build_path; !built.empty()) paths.push_back(built);
    return paths;
}

const void* open_first(const ModuleSpec& spec, Accept accept, std::string& path, std::string& why) {
    for (const std::string& candidate : candidates(spec)) {
        if (!std::filesystem::exists(candidate)) {
            why += "\n  " + candidate + ": no such file";
            continue;
        }
        void* handle = ::dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (handle == nullptr) {
            const char* reason = ::dlerror();
            why += "\n  " + candidate + ": " + (reason ? reason : "dlopen failed");
            continue;
        }
        std::string reason = "no factory " + std::string(spec.factory_symbol);
        void* factory = ::dlsym(handle, spec.factory_symbol);
        if (const void* api = factory ? accept(factory, reason) : nullptr) {
            path = candidate;
            return api;  // never closed: modules keep process-wide state
        }
        why += "\n  " + candidate + ": " + reason;
        ::dlclose(handle);
    }
    return nullptr;
}

}  // namespace quartic::plugin
