// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Work on threads, the ways the program needs: jobs in any order (parallel_for), jobs that
// add jobs (a run's figures, each built and then its files rendered, run_tasks), and a
// sequence's items made on workers while the calling thread uses them in order (an
// animation's frames drawn ahead while the encoders take them one by one,
// ordered_pipeline). What a job or item is cannot depend on the threads, so the result is
// the same with any number of them.
#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <iterator>
#include <mutex>
#include <optional>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

namespace quartic::report {

namespace detail {
// The threads a job running on this thread may use itself; 0 outside any parallel_for.
inline thread_local unsigned thread_share = 0;
}  // namespace detail

// The threads a job may start for itself: the machine's (at least 1), divided among the
// threads of every parallel_for that runs it, so that work nested in a run's --jobs does
// not multiply them.
inline unsigned available_threads() {
    return detail::thread_share > 0 ? detail::thread_share
                                    : std::max(1u, std::thread::hardware_concurrency());
}

// Runs job(i) for i in [0, n) on `threads` threads, the calling one among them; every job
// runs, and the first failure is rethrown once all have ended. Within a job,
// available_threads() is this call's share of the threads it had.
template <class Job>
void parallel_for(std::size_t n, unsigned threads, const Job& job) {
    std::atomic<std::size_t> next{0};
    std::exception_ptr failure;
    std::mutex failure_mutex;
    const auto used = unsigned(std::max<std::size_t>(1, std::min<std::size_t>(threads, n)));
    const unsigned share = std::max(1u, available_threads() / used);
    auto worker = [&] {
        const unsigned outer = std::exchange(detail::thread_share, share);
        struct Restore {
            unsigned value;
            ~Restore() { detail::thread_share = value; }
        } restore{outer};
        for (std::size_t i; (i = next++) < n;) {
            try {
                job(i);
            } catch (...) {
                std::lock_guard lock(failure_mutex);
                if (!failure) failure = std::current_exception();
            }
        }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < std::min<std::size_t>(threads, n); ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
}

// Runs run(task, spawn) for each of `tasks` and for each task a run adds by spawn(task), on
// `threads` threads, the calling one among them, until none is left. The last task added
// runs first, so that a figure's files are rendered soon after it is built and the run
// holds few built figures at once; a task for which alone(task) holds never runs beside
// another such (a run draws one raster at a time), and a thread then takes the last task
// added that may run, or waits. Every task runs; the first failure is rethrown once all
// have ended. Within a task, available_threads() is as in parallel_for.
template <class Task, class Run, class Alone>
void run_tasks(std::vector<Task> tasks, unsigned threads, const Run& run, const Alone& alone) {
    std::vector<Task> stack(std::make_move_iterator(tasks.rbegin()),
                            std::make_move_iterator(tasks.rend()));
    std::mutex m;
    std::condition_variable changed;
    unsigned busy = 0;        // tasks running
    bool alone_busy = false;  // one of them is a task that runs alone
    std::exception_ptr failure;
    const auto spawn = [&](Task t) {
        {
            std::lock_guard lock(m);
            stack.push_back(std::move(t));
        }
        changed.notify_one();
    };
    // The last task added that may run now, or stack.end().
    const auto runnable = [&] {
        for (auto it = stack.end(); it != stack.begin();)
            if (--it; !alone_busy || !alone(std::as_const(*it))) return it;
        return stack.end();
    };
    threads = std::max(1u, threads);
    const unsigned share = std::max(1u, available_threads() / threads);
    auto worker = [&] {
        const unsigned outer = std::exchange(detail::thread_share, share);
        struct Restore {
            unsigned value;
            ~Restore() { detail::thread_share = value; }
        } restore{outer};
        std::unique_lock lock(m);
        for (;;) {
            auto next = stack.end();
            changed.wait(lock, [&] {
                next = runnable();
                return next != stack.end() || (stack.empty() && busy == 0);
            });
            if (next == stack.end()) break;  // nothing left, and nothing running can add more
            Task t = std::move(*next);
            stack.erase(next);
            const bool by_itself = alone(std::as_const(t));
            ++busy;
            alone_busy = alone_busy || by_itself;
            lock.unlock();
            try {
                run(t, spawn);
            } catch (...) {
                lock.lock();
                if (!failure) failure = std::current_exception();
                lock.unlock();
            }
            lock.lock();
            --busy;
            if (by_itself) {
                alone_busy = false;
                changed.notify_all();
            }
        }
        changed.notify_all();
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
}

// The same with no task that runs alone.
template <class Task, class Run>
void run_tasks(std::vector<Task> tasks, unsigned threads, const Run& run) {
    run_tasks(std::move(tasks), threads, run, [](const Task&) { return false; });
}

// Calls make(k) for k in [0, n) on `workers` threads, at most `window` items ahead of the
// one in use, and use(k, item) in order of k on the calling thread, after start() there
// once the workers have started (what use needs and the items do not, readied while the
// first items are made). The first exception (from start, make or use) stops the workers
// and is rethrown once they have ended.
template <class Make, class Use, class Start>
void ordered_pipeline(int n, int workers, int window, const Make& make, const Use& use,
                      const Start& start) {
    using Item = std::invoke_result_t<const Make&, int>;
    struct Slot {
        std::optional<Item> item;
        std::exception_ptr failure;
    };
    std::vector<Slot> slots(static_cast<std::size_t>(window));
    std::mutex m;
    std::condition_variable changed;
    int next = 0, used = 0;  // the next item to make, the items used
    bool stop = false;

    auto worker = [&] {
        for (;;) {
            int k;
            {
                std::unique_lock lock(m);
                changed.wait(lock, [&] { return stop || next >= n || next < used + window; });
                if (stop || next >= n) return;
                k = next++;
            }
            Slot done;
            try {
                done.item.emplace(make(k));
            } catch (...) {
                done.failure = std::current_exception();
            }
            std::lock_guard lock(m);
            slots[static_cast<std::size_t>(k % window)] = std::move(done);
            changed.notify_all();
        }
    };
    std::vector<std::thread> pool;
    for (int w = 0; w < std::max(workers, 1) && w < n; ++w) pool.emplace_back(worker);

    std::exception_ptr failure;
    try {
        start();
    } catch (...) {
        failure = std::current_exception();
        std::lock_guard lock(m);
        stop = true;
        changed.notify_all();
    }
    for (int k = 0; k < n && !failure; ++k) {
        Slot slot;
        {
            std::unique_lock lock(m);
            Slot& s = slots[static_cast<std::size_t>(k % window)];
            changed.wait(lock, [&] { return s.item || s.failure; });
            slot = std::move(s);
            s = Slot{};
        }
        failure = slot.failure;
        if (!failure) try {
                use(k, *slot.item);
            } catch (...) {
                failure = std::current_exception();
            }
        std::lock_guard lock(m);
        used = k + 1;
        if (failure) stop = true;
        changed.notify_all();
    }
    for (std::thread& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
}

// The same with nothing to ready.
template <class Make, class Use>
void ordered_pipeline(int n, int workers, int window, const Make& make, const Use& use) {
    ordered_pipeline(n, workers, window, make, use, [] {});
}

}  // namespace quartic::report
