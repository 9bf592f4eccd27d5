// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Things costly to make afresh (a raster's storage of a few MB, whose first-touch page
// faults cost more than drawing into it; a deflate compressor's tables), given back after
// use and taken again by any thread. At most one per hardware thread is kept, so that a
// process drawing one PNG at a time holds one of each however many threads it ran
// (docs/design.md §4, "Where the time goes").
#include <algorithm>
#include <cstddef>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

namespace quartic::plot::detail {

template <class T>
class Kept {
public:
    // The kept thing that `rank` scores highest among those it scores above 0, taken out;
    // none when no thing scores above 0.
    template <class Rank>
    std::optional<T> take(const Rank& rank) {
        std::lock_guard lock(mutex_);
        auto best = things_.end();
        double best_score = 0;
        for (auto it = things_.begin(); it != things_.end(); ++it)
            if (const double s = rank(std::as_const(*it)); s > best_score) {
                best = it;
                best_score = s;
            }
        if (best == things_.end()) return std::nullopt;
        std::optional<T> out(std::move(*best));
        things_.erase(best);
        return out;
    }

    // Keeps `thing` for a later take, unless as many as the machine has threads are kept.
    void give_back(T thing) {
        std::lock_guard lock(mutex_);
        if (things_.size() < std::max(1u, std::thread::hardware_concurrency()))
            things_.push_back(std::move(thing));
    }

    // How many are kept (for tests).
    std::size_t size() {
        std::lock_guard lock(mutex_);
        return things_.size();
    }

private:
    std::mutex mutex_;
    std::vector<T> things_;
};

}  // namespace quartic::plot::detail
