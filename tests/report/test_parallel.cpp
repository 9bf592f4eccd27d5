// SPDX-License-Identifier: BSD-3-Clause
#include "report/parallel.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <numeric>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

using quartic::report::ordered_pipeline;

namespace {

// Items that take longer the smaller k is (mod 5), so that later ones finish first.
int slow_square(int k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2 * (4 - k % 5)));
    return k * k;
}

}  // namespace

TEST_CASE("ordered_pipeline: every item used once, in order, whatever the workers",
          "[report][pipeline]") {
    for (int workers : {1, 2, 5}) {
        INFO(workers << " workers");
        std::vector<int> order, values;
        ordered_pipeline(23, workers, 2 * workers, slow_square, [&](int k, int v) {
            order.push_back(k);
            values.push_back(v);
        });
        REQUIRE(order.size() == 23);
        for (int k = 0; k < 23; ++k) {
            CHECK(order[std::size_t(k)] == k);
            CHECK(values[std::size_t(k)] == k * k);
        }
    }
}

TEST_CASE("ordered_pipeline: no item is made more than `window` ahead of the one in use",
          "[report][pipeline]") {
    std::atomic<int> in_use{0}, furthest_ahead{0};
    auto make = [&](int k) {
        for (int ahead = k - in_use.load(), seen = furthest_ahead.load();
             ahead > seen && !furthest_ahead.compare_exchange_weak(seen, ahead);) {}
        return k;
    };
    ordered_pipeline(40, 3, 4, make, [&](int k, int) {
        in_use = k;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    });
    CHECK(furthest_ahead.load() <= 4);
    CHECK(furthest_ahead.load() >= 1);  // the workers did run ahead
}

TEST_CASE("ordered_pipeline: start runs once on the calling thread, before the first use",
          "[report][pipeline]") {
    const std::thread::id caller = std::this_thread::get_id();
    std::atomic<int> made{0};
    int starts = 0, used_before_start = 0;
    std::thread::id start_thread;
    ordered_pipeline(
        12, 2, 4,
        [&](int k) {
            ++made;
            return k;
        },
        [&](int, int) { used_before_start += starts == 0; },
        [&] {
            ++starts;
            start_thread = std::this_thread::get_id();
        });
    CHECK(starts == 1);
    CHECK(start_thread == caller);
    CHECK(used_before_start == 0);
    CHECK(made.load() == 12);
    // A start that fails stops the workers; nothing is used.
    int used = 0;
    CHECK_THROWS_WITH(ordered_pipeline(
                          50, 2, 4, slow_square, [&](int, int) { ++used; },
                          [] { throw std::runtime_error("no module"); }),
                      "no module");
    CHECK(used == 0);
}

TEST_CASE("ordered_pipeline: a failure in make or in use stops it and is rethrown",
          "[report][pipeline]") {
    std::vector<int> used;
    auto make = [](int k) {
        if (k == 7) throw std::runtime_error("frame 7 failed");
        return k;
    };
    REQUIRE_THROWS_WITH(ordered_pipeline(30, 2, 4, make, [&](int k, int) { used.push_back(k); }),
                        "frame 7 failed");
    CHECK(used.size() == 7);  // 0..6, none after the failure

    std::atomic<int> made{0};
    auto count = [&](int k) {
        ++made;
        return k;
    };
    REQUIRE_THROWS_WITH(ordered_pipeline(1000, 2, 4, count,
                                         [](int k, int) {
                                             if (k == 3) throw std::invalid_argument("use 3");
                                         }),
                        "use 3");
    CHECK(made.load() <= 3 + 1 + 4);  // the workers stopped within a window of it
}

TEST_CASE("parallel_for: every job runs once, and the first failure is rethrown after all end",
          "[report][pipeline]") {
    using quartic::report::parallel_for;
    for (unsigned threads : {1u, 2u, 7u}) {
        INFO(threads << " threads");
        std::vector<std::atomic<int>> runs(50);
        parallel_for(runs.size(), threads, [&](std::size_t i) { ++runs[i]; });
        for (const auto& r : runs) CHECK(r.load() == 1);
    }
    std::atomic<int> ran{0};
    REQUIRE_THROWS_WITH(parallel_for(20, 3,
                                     [&](std::size_t i) {
                                         ++ran;
                                         if (i == 4) throw std::runtime_error("job 4 failed");
                                     }),
                        "job 4 failed");
    CHECK(ran.load() == 20);  // a failure does not stop the other jobs
}

TEST_CASE("parallel_for: a job's own threads are its share of the run's, not more",
          "[report][parallel]") {
    using quartic::report::available_threads;
    using quartic::report::parallel_for;
    const unsigned all = std::max(1u, std::thread::hardware_concurrency());
    CHECK(available_threads() == all);
    for (unsigned threads : {1u, 2u, all, 2 * all}) {
        INFO(threads << " threads of " << all);
        std::vector<unsigned> seen(8), nested(8);
        parallel_for(8, threads, [&](std::size_t i) {
            seen[i] = available_threads();
            // A job that splits its work again divides its share once more.
            parallel_for(2, 2, [&](std::size_t j) {
                if (j == 0) nested[i] = available_threads();
            });
        });
        const unsigned share = std::max(1u, all / std::min(threads, 8u));
        for (std::size_t i = 0; i < 8; ++i) {
            CHECK(seen[i] == share);
            CHECK(nested[i] == std::max(1u, share / 2));
        }
    }
    CHECK(available_threads() == all);  // restored on the calling thread
}

TEST_CASE("run_tasks: every task and every task it adds runs once, whatever the threads",
          "[report][parallel]") {
    using quartic::report::run_tasks;
    for (unsigned threads : {1u, 2u, 7u}) {
        INFO(threads << " threads");
        // Tasks 0..9 each add 10 + 10k and 11 + 10k after a pause, while the other threads
        // have nothing left but must wait for them.
        std::vector<std::atomic<int>> runs(120);
        std::vector<int> first(10);
        std::iota(first.begin(), first.end(), 0);
        run_tasks(first, threads, [&](int t, const auto& spawn) {
            ++runs[std::size_t(t)];
            if (t >= 10) return;
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
            spawn(10 + 10 * t);
            spawn(11 + 10 * t);
        });
        for (std::size_t t = 0; t < runs.size(); ++t)
            CHECK(runs[t].load() == (t < 10 || (t < 102 && t % 10 <= 1) ? 1 : 0));
    }
}

TEST_CASE("run_tasks: the task added last runs first, and a failure is rethrown after all end",
          "[report][parallel]") {
    using quartic::report::run_tasks;
    std::vector<int> order;
    run_tasks(std::vector<int>{0, 1}, 1, [&](int t, const auto& spawn) {
        order.push_back(t);
        if (t == 0) {
            spawn(10);
            spawn(11);
        }
    });
    CHECK(order == std::vector<int>{0, 11, 10, 1});
    std::atomic<int> ran{0};
    REQUIRE_THROWS_WITH(run_tasks(std::vector<int>{0, 1, 2, 3}, 2,
                                  [&](int t, const auto& spawn) {
                                      ++ran;
                                      if (t == 1) spawn(4);
                                      if (t == 2) throw std::runtime_error("task 2 failed");
                                  }),
                        "task 2 failed");
    CHECK(ran.load() == 5);
}

TEST_CASE(
    "run_tasks: a task that runs alone never runs beside another such, and the others "
    "go on beside it",
    "[report][parallel]") {
    using quartic::report::run_tasks;
    for (unsigned threads : {1u, 2u, 4u}) {
        INFO(threads << " threads");
        // Tasks 0..7 each add an alone task 100 + t and a shared one 200 + t.
        std::atomic<int> alone_now{0}, most_alone{0}, shared_beside_alone{0};
        std::vector<std::atomic<int>> runs(208);
        std::vector<int> first(8);
        std::iota(first.begin(), first.end(), 0);
        const auto alone = [](int t) { return t >= 100 && t < 200; };
        const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(2);
        run_tasks(
            first, threads,
            [&](int t, const auto& spawn) {
                ++runs[std::size_t(t)];
                if (t < 8) {
                    spawn(100 + t);
                    spawn(200 + t);
                    return;
                }
                if (alone(t)) {
                    const int now = ++alone_now;
                    int seen = most_alone.load();
                    while (now > seen && !most_alone.compare_exchange_weak(seen, now)) {}
                    // With another thread, a shared task must start while this one runs
                    // (bounded, so that a scheduler that holds them back fails, not hangs).
                    do std::this_thread::sleep_for(std::chrono::milliseconds(1));
                    while (threads > 1 && shared_beside_alone.load() == 0 &&
                           std::chrono::steady_clock::now() < until);
                    --alone_now;
                } else {
                    if (alone_now.load() > 0) ++shared_beside_alone;
                    std::this_thread::sleep_for(std::chrono::milliseconds(1));
                }
            },
            alone);
        for (std::size_t t = 0; t < runs.size(); ++t)
            CHECK(runs[t].load() == (t < 8 || (t >= 100 && t < 108) || t >= 200 ? 1 : 0));
        CHECK(most_alone.load() == 1);
        if (threads > 1) CHECK(shared_beside_alone.load() > 0);
    }
}
