#include "video/detail/module_loader.hpp"

#include "video/error.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>

#ifndef QUARTIC_VIDEO_BUILD_MODULE
#define QUARTIC_VIDEO_BUILD_MODULE ""
#endif

namespace quartic::video::detail {
namespace {

std::string executable_directory() {
    std::error_code ec;
    std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? std::string() : exe.parent_path().string();
}

// Opens one candidate; on failure appends "path: reason" to why.
const qvid_api* try_open(const std::string& path, std::string& why) {
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
        const char* reason = ::dlerror();
        why += "\n  " + path + ": " + (reason ? reason : "dlopen failed");
        return nullptr;
    }
    auto factory = reinterpret_cast<qvid_factory>(::dlsym(handle, QVID_FACTORY_SYMBOL));
    const qvid_api* api = factory ? factory() : nullptr;
    if (api == nullptr || api->abi_version != QVID_ABI_VERSION) {
        why += "\n  " + path + ": not a quartic_video_mp4 module of ABI version " +
               std::to_string(QVID_ABI_VERSION);
        ::dlclose(handle);
        return nullptr;
    }
    return api;  // never closed: libav* keeps process-wide state (log callback, codecs)
}

}  // namespace

std::vector<std::string> module_candidates() {
    const char* override_path = std::getenv(module_env_var);
    if (override_path != nullptr && *override_path != '\0') return {override_path};
    std::vector<std::string> paths;
    if (std::string dir = executable_directory(); !dir.empty())
        paths.push_back(dir + "/" + module_file_name);
    if (std::string built = QUARTIC_VIDEO_BUILD_MODULE; !built.empty()) paths.push_back(built);
    return paths;
}

const LoadedModule& load_module() {
    static std::mutex mutex;
    static LoadedModule loaded;
    std::lock_guard lock(mutex);
    if (loaded.api != nullptr) return loaded;
    std::string why;
    for (const std::string& path : module_candidates()) {
        if (!std::filesystem::exists(path)) {
            why += "\n  " + path + ": no such file";
            continue;
        }
        if (const qvid_api* api = try_open(path, why)) {
            loaded = {api, path};
            return loaded;
        }
    }
    throw ModuleError(std::string("video: cannot load the MP4 module ") + module_file_name +
                      " (set " + module_env_var + " to its path); tried:" + why);
}

}  // namespace quartic::video::detail
