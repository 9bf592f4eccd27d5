// SPDX-License-Identifier: BSD-3-Clause
#include "video/ffmpeg/av_log.hpp"

extern "C" {
#include <libavutil/log.h>
}

#include <cstdarg>
#include <cstdio>
#include <mutex>

namespace quartic::video::ffmpeg {
namespace {

thread_local std::string last_error;

void keep_errors(void*, int level, const char* format, va_list args) {
    if (level > AV_LOG_ERROR) return;
    char line[512];
    (void)std::vsnprintf(line, sizeof line, format, args);  // a long line is cut: enough
    last_error = line;
    while (!last_error.empty() && last_error.back() == '\n') last_error.pop_back();
}

}  // namespace

void install_av_log() {
    static std::once_flag once;
    std::call_once(once, [] { av_log_set_callback(keep_errors); });
}

std::string last_av_error() {
    std::string text = last_error.empty() ? "" : "; libav: " + last_error;
    last_error.clear();
    return text;
}

}  // namespace quartic::video::ffmpeg
