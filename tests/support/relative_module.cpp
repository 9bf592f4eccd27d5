// SPDX-License-Identifier: BSD-3-Clause
#include "relative_module.hpp"

#include <filesystem>

#include "temp_dir.hpp"

namespace quartic::test {

RelativeModuleRun run_with_relative_module(const std::string& probe, const std::string& module,
                                           const std::string& env_var) {
    namespace fs = std::filesystem;
    const TempDir dir;
    fs::create_directories(dir.path() / "decoy");
    fs::copy_file(module, dir / "mine.so");
    fs::copy_file(probe, dir / "decoy/mine.so");
    const CommandResult r =
        run_command("cd '" + dir.path().string() + "' && env LD_LIBRARY_PATH='" + (dir / "decoy") +
                    "' " + env_var + "=mine.so " + probe + " module");
    return {r, dir / "mine.so"};
}

}  // namespace quartic::test
