// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The prepared frames a writer has finished with, kept for its next prepares (any thread),
// so that the frames of a clip reuse their buffers rather than fault in new pages.
#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "video/animation.hpp"
#include "video/error.hpp"

namespace quartic::video::detail {

template <class Prepared>
class FramePool {
public:
    // A spare frame if there is one (its buffers as the last frame left them), else a new one.
    std::unique_ptr<Prepared> take() const {
        {
            const std::lock_guard lock(mutex_);
            if (!spare_.empty()) {
                std::unique_ptr<Prepared> p = std::move(spare_.back());
                spare_.pop_back();
                return p;
            }
        }
        return std::make_unique<Prepared>();
    }

    // Kept for a later take, up to `capacity` frames (more are freed).
    void give(std::unique_ptr<Prepared> p) const {
        const std::lock_guard lock(mutex_);
        if (spare_.size() < capacity) spare_.push_back(std::move(p));
    }

private:
    static constexpr std::size_t capacity = 8;  // a pipeline's window and then some
    mutable std::mutex mutex_;
    mutable std::vector<std::unique_ptr<Prepared>> spare_;
};

// The frame as the writer's own type, when it is frame k as that writer (`who`) prepared
// it; Error otherwise.
template <class Prepared>
std::unique_ptr<Prepared> take_prepared(std::unique_ptr<PreparedFrame> frame, int k,
                                        const char* who) {
    const auto* own = dynamic_cast<const Prepared*>(frame.get());
    if (own == nullptr || own->k != k)
        throw Error(std::string(who) + "::add: expected frame " + std::to_string(k) +
                    " as this writer's prepare made it");
    return std::unique_ptr<Prepared>(static_cast<Prepared*>(frame.release()));
}

}  // namespace quartic::video::detail
