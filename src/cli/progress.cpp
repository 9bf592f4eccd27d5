// SPDX-License-Identifier: BSD-3-Clause
#include "cli/progress.hpp"

#include <unistd.h>

#include <algorithm>

#include <fmt/format.h>

#include "cli/output.hpp"

namespace quartic::cli {

namespace {

constexpr auto first_draw = std::chrono::seconds(1);
constexpr auto redraw = std::chrono::milliseconds(200);
constexpr int bar_width = 24;

}  // namespace

bool stderr_is_terminal() noexcept { return ::isatty(STDERR_FILENO) == 1; }

ProgressBar::ProgressBar(std::string command, long figures, long frames, bool enabled)
    : command_(std::move(command)),
      figures_total_(figures),
      frames_total_(frames),
      start_(std::chrono::steady_clock::now()),
      enabled_(enabled) {
    if (enabled_) ticker_ = std::thread([this] { tick(); });
}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::figure_done() noexcept { ++figures_; }
void ProgressBar::frame_done() noexcept { ++frames_; }

std::string ProgressBar::line(double seconds) const {
    // A figure weighs as much as one frame: animations dominate the time of a run.
    const long total = std::max(1L, figures_total_ + frames_total_);
    const long done = std::min(total, figures_.load() + frames_.load());
    const int filled = int(bar_width * done / total);
    std::string text = fmt::format(
        "quartic-report {}: [{}{}] {}/{} figures", command_, std::string(std::size_t(filled), '#'),
        std::string(std::size_t(bar_width - filled), '.'), figures_.load(), figures_total_);
    if (frames_total_ > 0) text += fmt::format(", {}/{} frames", frames_.load(), frames_total_);
    return text + fmt::format(", {:.0f} s", seconds);
}

void ProgressBar::tick() {
    std::unique_lock lock(mutex_);
    if (wake_.wait_until(lock, start_ + first_draw, [this] { return stop_; })) return;
    do {
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        print_status(line(s));
    } while (!wake_.wait_for(lock, redraw, [this] { return stop_; }));
    print_status("");
}

void ProgressBar::finish() noexcept {
    if (!ticker_.joinable()) return;
    {
        const std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    ticker_.join();
}

}  // namespace quartic::cli
