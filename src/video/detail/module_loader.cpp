#include "video/detail/module_loader.hpp"

#include "video/error.hpp"
#include "plugin/loader.hpp"

#include <mutex>

#ifndef QUARTIC_VIDEO_BUILD_MODULE
#define QUARTIC_VIDEO_BUILD_MODULE ""
#endif

namespace quartic::video::detail {
namespace {

const plugin::ModuleSpec spec{module_file_name, module_env_var, QUARTIC_VIDEO_BUILD_MODULE,
                              QVID_FACTORY_SYMBOL};

// The module's table, if its ABI is this program's.
const void* accept(void* factory, std::string& reason) {
    const qvid_api* api = reinterpret_cast<qvid_factory>(factory)();
    if (api != nullptr && api->abi_version == QVID_ABI_VERSION) return api;
    reason = "not a quartic_video_mp4 module of ABI version " + std::to_string(QVID_ABI_VERSION);
    return nullptr;
}

}  // namespace

std::vector<std::string> module_candidates() { return plugin::candidates(spec); }

const LoadedModule& load_module() {
    static std::mutex mutex;
    static LoadedModule loaded;
    std::lock_guard lock(mutex);
    if (loaded.api != nullptr) return loaded;
    std::string path, why;
    if (const void* api = plugin::open_first(spec, accept, path, why)) {
        loaded = {static_cast<const qvid_api*>(api),
                  path};  // never closed: libav keeps process-wide state
        return loaded;
    }
    throw ModuleError(std::string("video: cannot load the MP4 module ") + module_file_name +
                      " (set " + module_env_var + " to its path); tried:" + why);
}

}  // namespace quartic::video::detail
