#include "render3d/detail/module_loader.hpp"

#include "render3d/detail/environment.hpp"
#include "render3d/error.hpp"
#include "plugin/loader.hpp"

#include <mutex>

#ifndef QUARTIC_RENDER3D_BUILD_MODULE
#define QUARTIC_RENDER3D_BUILD_MODULE ""
#endif

namespace quartic::render3d::detail {
namespace {

const plugin::ModuleSpec spec{module_file_name, module_env_var, QUARTIC_RENDER3D_BUILD_MODULE,
                              QR3D_FACTORY_SYMBOL};

// The module's table, if its ABI is this program's.
const void* accept(void* factory, std::string& reason) {
    const qr3d_api* api = reinterpret_cast<qr3d_factory>(factory)();
    if (api != nullptr && api->abi_version == QR3D_ABI_VERSION) return api;
    reason = "not a quartic_render3d_gl module of ABI version " + std::to_string(QR3D_ABI_VERSION);
    return nullptr;
}

}  // namespace

std::vector<std::string> module_candidates() { return plugin::candidates(spec); }

const LoadedModule& load_module() {
    static std::mutex mutex;
    static LoadedModule loaded;
    std::lock_guard lock(mutex);
    if (loaded.api != nullptr) return loaded;
    sanitize_gallium_driver();
    std::string path, why;
    if (const void* api = plugin::open_first(spec, accept, path, why)) {
        loaded = {static_cast<const qr3d_api*>(api),
                  path};  // never closed: the thread-local contexts live inside it
        return loaded;
    }
    throw ModuleError(std::string("render3d: cannot load the 3D module ") + module_file_name +
                      " (set " + module_env_var + " to its path); tried:" + why);
}

}  // namespace quartic::render3d::detail
