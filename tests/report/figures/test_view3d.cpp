// SPDX-License-Identifier: BSD-3-Clause
// report/figures/view3d.hpp: an image source that keeps its last image.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <thread>
#include <vector>

#include "report/figures/view3d.hpp"

using namespace quartic;
using report::detail::keeping_last;

namespace {

// A maker that counts its calls and answers with w × h pixels of the value w + h.
plot::ImageRender counting(std::atomic<int>& made) {
    return [&made](int w, int h) {
        ++made;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));  // others arrive meanwhile
        return plot::Raster(w, h, std::uint32_t(w + h));
    };
}

}  // namespace

TEST_CASE("keeping_last: made once for the same pixels, again for others", "[view3d]") {
    std::atomic<int> made{0};
    const auto source = keeping_last(counting(made));
    const plot::Raster a = source(30, 20);
    const plot::Raster b = source(30, 20);
    CHECK(made == 1);
    CHECK(a.pixels == b.pixels);
    CHECK(b.width == 30);
    const plot::Raster c = source(40, 20);
    CHECK(made == 2);
    CHECK(c.width == 40);
    CHECK(c.at(0, 0) == 60);
    source(30, 20);  // only the last is kept
    CHECK(made == 3);
    // A copy of the source (a copied figure) shares what it keeps.
    const auto copy = source;
    copy(30, 20);
    CHECK(made == 3);
}

TEST_CASE("keeping_last: threads asking at once wait for one image", "[view3d]") {
    std::atomic<int> made{0};
    const auto source = keeping_last(counting(made));
    std::vector<plot::Raster> got(4);
    {
        std::vector<std::jthread> threads;
        for (std::size_t i = 0; i < got.size(); ++i)
            threads.emplace_back([&, i] { got[i] = source(16, 8); });
    }
    CHECK(made == 1);
    for (const plot::Raster& r : got) {
        CHECK(r.width == 16);
        CHECK(r.pixels == got[0].pixels);
    }
}
