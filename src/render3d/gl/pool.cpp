// SPDX-License-Identifier: BSD-3-Clause
#include "render3d/gl/pool.hpp"

#include <algorithm>
#include <condition_variable>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

namespace quartic::render3d::gl {
namespace {

// The contexts kept for one sample count.
struct ForSamples {
    std::vector<Context*> idle;
    unsigned made = 0;
};

struct Pool {
    std::mutex mutex;
    std::condition_variable returned;
    std::map<int, ForSamples> by_samples;
    const unsigned limit = std::clamp(std::thread::hardware_concurrency(), 1u, 4u);
};

// Never destroyed: its contexts live as long as the process (pool.hpp).
Pool& pool() {
    static Pool* const p = new Pool;  // NOLINT(cppcoreguidelines-owning-memory)
    return *p;
}

Context* take(int samples) {
    Pool& p = pool();
    std::unique_lock lock(p.mutex);
    ForSamples& kept = p.by_samples[samples];
    p.returned.wait(lock, [&] { return !kept.idle.empty() || kept.made < p.limit; });
    if (!kept.idle.empty()) {
        Context* c = kept.idle.back();
        kept.idle.pop_back();
        return c;
    }
    ++kept.made;
    lock.unlock();
    try {
        return new Context;  // NOLINT(cppcoreguidelines-owning-memory): kept by the pool
    } catch (...) {
        lock.lock();
        --kept.made;
        lock.unlock();
        p.returned.notify_all();
        throw;
    }
}

void give_back(int samples, Context* c) {
    Pool& p = pool();
    {
        const std::lock_guard lock(p.mutex);
        p.by_samples[samples].idle.push_back(c);
    }
    p.returned.notify_all();  // the waiters may wait for other counts
}

}  // namespace

LeasedContext::LeasedContext(int samples) : samples_(samples), context_(take(samples)) {
    try {
        context_->make_current();
    } catch (...) {
        give_back(samples_, context_);
        throw;
    }
}

LeasedContext::~LeasedContext() {
    Context::release();
    give_back(samples_, context_);
}

}  // namespace quartic::render3d::gl
