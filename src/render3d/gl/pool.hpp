// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The module's contexts, shared by the threads that render: each is lent to one thread at
// a time for one call and made current there. They are kept by the sample count of the
// frames they draw, at most one a core (up to four) for each count, so that a context's
// targets, sized for its frames, serve the next frame of the same kind (an animation's
// frames take 2 samples, stills 4) instead of being made again. Threads beyond that wait
// for a context of their count to come back: more threads than contexts then draw a
// frame's 2D part while others rasterize (docs/design.md §4, "Where the clip's frames
// wait"), and a thread that ends leaves no context behind. The contexts are made on
// demand and kept until the process ends (creating and destroying one leaks inside Mesa).
#include "render3d/gl/context.hpp"

namespace quartic::render3d::gl {

class LeasedContext {
public:
    // Takes an idle context kept for `samples`, or makes one while fewer than the limit
    // exist for it, or waits for one; it is then current on this thread. Throws
    // std::runtime_error if making one fails (the next lease tries again).
    explicit LeasedContext(int samples);
    // Releases the context from this thread and gives it back.
    ~LeasedContext();
    LeasedContext(const LeasedContext&) = delete;
    LeasedContext& operator=(const LeasedContext&) = delete;

    Context& operator*() const { return *context_; }
    Context* operator->() const { return context_; }

private:
    int samples_;
    Context* context_;
};

}  // namespace quartic::render3d::gl
