// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A relative module override (plugin/loader.hpp): `PROBE module` run from a directory that
// holds MODULE as mine.so, with ENV_VAR=mine.so, and on LD_LIBRARY_PATH (which the system's
// loader searches for a name without '/') a mine.so that is no module, a copy of the probe.
#include <string>

#include "command.hpp"

namespace quartic::test {

struct RelativeModuleRun {
    CommandResult result;  // the probe's: exit 0 and the path loaded when it is the right one
    std::string expected;  // the absolute path of the current directory's mine.so
};

RelativeModuleRun run_with_relative_module(const std::string& probe, const std::string& module,
                                           const std::string& env_var);

}  // namespace quartic::test
