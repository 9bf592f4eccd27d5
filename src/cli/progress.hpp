// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A progress bar on stderr for runs and checks that take over a second (docs/design.md
// §3, Streams): figures done of the total and, for animations, frames done of the
// total, redrawn on one terminal line. It is off with --quiet or when stderr is not a
// terminal (a log or a pipe gets no control characters), and shows nothing during the
// first second. Thread-safe: render threads advance it.
//
//   ProgressBar bar("run", figures, frames, !quiet && stderr_is_terminal());
//   ... bar.figure_done(); ... bar.frame_done(); ...
//   bar.finish();  // clears the line
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace quartic::cli {

bool stderr_is_terminal() noexcept;

class ProgressBar {
public:
    ProgressBar(std::string command, long figures, long frames, bool enabled);
    ~ProgressBar();
    ProgressBar(const ProgressBar&) = delete;
    ProgressBar& operator=(const ProgressBar&) = delete;

    void figure_done() noexcept;
    void frame_done() noexcept;
    // Stops redrawing and clears the line (also done by the destructor).
    void finish() noexcept;

private:
    // The text of the bar after `seconds`.
    std::string line(double seconds) const;
    void tick();

    std::string command_;
    long figures_total_, frames_total_;
    std::atomic<long> figures_{0}, frames_{0};
    std::chrono::steady_clock::time_point start_;
    bool enabled_;
    bool stop_ = false;  // under mutex_
    std::mutex mutex_;
    std::condition_variable wake_;
    std::thread ticker_;
};

}  // namespace quartic::cli
