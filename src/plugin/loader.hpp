// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Finding and loading an optional module (render3d's GL module, video's MP4 module) on
// first use: code whose libraries cost start-up and memory is linked only into a module.
// Knows nothing of what a module holds but its C table's first field, abi_version.
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

namespace quartic::plugin {

struct ModuleSpec {
    const char* layer;           // "render3d", the messages' prefix
    const char* what;            // "3D module"
    const char* file_name;       // "quartic_render3d_gl.so"
    const char* env_var;         // an override path, tried alone when set
    const char* build_path;      // the build tree's copy ("" for none)
    const char* missing;         // why the build has no module ("" if it has one)
    const char* factory_symbol;  // the one exported function, returning the module's table
    std::uint32_t version;       // the ABI version asked of the factory
};

// Where to look, in order (docs/design.md §1, "Installed files"): the environment override
// alone when set (made absolute against the current directory, so that the file checked is
// the file loaded); else the installed place relative to the home, by default the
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

// The factory each module exports, as bgfx_get_interface(version): its table of that ABI
// version, or null when it has none. The version is checked here, once, at the boundary.
template <class Table>
using Factory = const Table* (*)(std::uint32_t version);

namespace detail {

// Calls a factory found by name; the table if its abi_version is `version`, else null.
using Call = const void* (*)(void* factory, std::uint32_t version);

struct Opened {
    const void* table = nullptr;
    std::string path;
};

// Opens the first candidate whose factory gives a table of spec.version; the module stays
// loaded. When none does, the table is null and `failure` says so, listing each path tried
// and its reason.
Opened open_first(const ModuleSpec& spec, Call call, std::string& failure);

}  // namespace detail

// One module of C table Table (a struct whose first field is `uint32_t abi_version`),
// loaded on the first call (thread-safe) and kept until exit. Error is the layer's
// exception for a module that cannot be loaded; a later call tries again.
template <class Table, class Error>
class Module {
public:
    explicit Module(const ModuleSpec& spec) : spec_(spec) {}

    const Table& table() { return *load().table; }
    std::string path() { return load().path; }
    std::vector<std::string> candidates() const { return plugin::candidates(spec_); }

private:
    struct Loaded {
        const Table* table = nullptr;
        std::string path;
    };

    static const void* call(void* factory, std::uint32_t version) {
        const Table* table = reinterpret_cast<Factory<Table>>(factory)(version);
        return table != nullptr && table->abi_version == version ? table : nullptr;
    }
    const Loaded& load() {
        std::lock_guard lock(mutex_);
        if (loaded_.table == nullptr) {
            std::string failure;
            detail::Opened opened = detail::open_first(spec_, &call, failure);
            if (opened.table == nullptr) throw Error(failure);
            loaded_ = {static_cast<const Table*>(opened.table), std::move(opened.path)};
        }
        return loaded_;  // never changes once set
    }

    ModuleSpec spec_;
    std::mutex mutex_;
    Loaded loaded_;
};

}  // namespace quartic::plugin
