// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The command's signal cleanup (docs/design.md §3, `run`).

namespace quartic::io {

// From here SIGINT, SIGTERM and SIGHUP remove the temporaries and staging directories being
// written (OutputDirectory) and end the process with 128 + the signal's number (130, 143,
// 129); a signal that arrives while sets are being renamed takes effect after the last
// rename of each. A signal ignored at start (nohup) stays ignored. Call once, before any
// thread starts; never in a process whose signals belong to someone else (Python).
void install_interrupt_cleanup();

}  // namespace quartic::io
