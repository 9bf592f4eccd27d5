// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What the signal handler of interrupt.hpp removes, and when it may (docs/design.md §3,
// `run`). The handler touches only lock-free atomics, unlink, rmdir and _exit
// (async-signal-safe).
#include <string>

namespace quartic::io::detail {

// A path the handler removes while the object lives: a file, or a directory (after every
// file). Register it before creating what it names, so that no moment leaves it behind.
class Registered {
public:
    enum class Kind { file, directory };
    Registered(const std::string& path, Kind kind);  // throws io::Error for a path too long
    ~Registered();
    Registered(const Registered&) = delete;
    Registered& operator=(const Registered&) = delete;

private:
    struct Entry* entry_;
};

// The renames of one set: a signal that comes meanwhile waits until no set is being
// renamed (any number at once, on any threads), then ends the process.
class RenamePhase {
public:
    RenamePhase();
    ~RenamePhase();
    RenamePhase(const RenamePhase&) = delete;
    RenamePhase& operator=(const RenamePhase&) = delete;
};

}  // namespace quartic::io::detail
