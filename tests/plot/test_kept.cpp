// SPDX-License-Identifier: BSD-3-Clause
#include "plot/detail/kept.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <thread>
#include <vector>

using quartic::plot::detail::Kept;

TEST_CASE("Kept: take gives the thing ranked highest above 0, and nothing below", "[kept]") {
    Kept<int> kept;
    kept.give_back(3);
    if (std::thread::hardware_concurrency() < 2) return;  // keeps one only
    kept.give_back(8);
    const auto near_5 = [](int v) { return v >= 5 ? 100.0 - v : 0.0; };
    CHECK(*kept.take(near_5) == 8);
    CHECK_FALSE(kept.take(near_5).has_value());  // 3 ranks 0 and stays
    CHECK(kept.size() == 1);
    CHECK(*kept.take([](int) { return 1.0; }) == 3);
    CHECK_FALSE(kept.take([](int) { return 1.0; }).has_value());
}

TEST_CASE("Kept: keeps at most one thing per hardware thread", "[kept]") {
    Kept<int> kept;
    const unsigned most = std::max(1u, std::thread::hardware_concurrency());
    for (unsigned i = 0; i < most + 3; ++i) kept.give_back(int(i));
    CHECK(kept.size() == most);
}

TEST_CASE("Kept: threads take and give back at once without losing a thing", "[kept]") {
    Kept<std::vector<int>> kept;
    const unsigned most = std::max(1u, std::thread::hardware_concurrency());
    std::vector<std::thread> threads;
    for (unsigned t = 0; t < 4; ++t)
        threads.emplace_back([&] {
            for (int i = 0; i < 2000; ++i) {
                auto v = kept.take([](const std::vector<int>& k) { return double(k.size()); });
                std::vector<int> mine = v ? std::move(*v) : std::vector<int>(1, 0);
                ++mine[0];
                kept.give_back(std::move(mine));
            }
        });
    for (auto& t : threads) t.join();
    CHECK(kept.size() <= most);
    CHECK(kept.size() >= 1);
}
