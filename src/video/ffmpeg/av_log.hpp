// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// libav* log messages: nothing is printed (libx264 reports its settings and statistics at
// the info level on every encoder it closes); the last error-level line of this thread is
// kept for the exception that follows it.
#include <string>

namespace quartic::video::ffmpeg {

// Installs the callback once per process (the module is the only libav* user).
void install_av_log();

// "; libav: MESSAGE" for the last error logged on this thread since the previous call,
// or "" (and clears it).
std::string last_av_error();

}  // namespace quartic::video::ffmpeg
