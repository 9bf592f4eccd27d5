// SPDX-License-Identifier: BSD-3-Clause
// detail::reserve_huge_page_heap: after it, a frame-sized allocation of the thread lies in
// memory the kernel may back with huge pages (smaps' THPeligible). Without the madvise, or
// without the 32 MiB threshold (the block would be a fresh mapping), it is not.
#include "render3d/detail/heap.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

namespace {

// The THPeligible flag of the mapping of /proc/self/smaps that holds p; -1 if none does.
int huge_page_eligible(const void* p) {
    const auto at = reinterpret_cast<std::uintptr_t>(p);
    std::ifstream smaps("/proc/self/smaps");
    std::string line;
    bool inside = false;
    while (std::getline(smaps, line)) {
        std::uintptr_t begin = 0, end = 0;
        char dash = 0;
        std::istringstream head(line);
        if (head >> std::hex >> begin >> dash >> end && dash == '-') {
            inside = begin <= at && at < end;
            continue;
        }
        if (inside && line.rfind("THPeligible:", 0) == 0)
            return std::stoi(line.substr(std::strlen("THPeligible:")));
    }
    return -1;
}

bool transparent_huge_pages_offered() {
    std::ifstream mode("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string text;
    std::getline(mode, text);
    return !text.empty() && text.find("[never]") == std::string::npos;
}

// On a new thread (a heap of its own): a 16 MiB block after the reservation (-2 if none was
// given; Catch's assertions stay on the test's thread).
int eligible_after_reserving() {
    int eligible = -2;
    std::thread([&] {
        quartic::render3d::detail::reserve_huge_page_heap();
        void* block = std::malloc(16 << 20);
        if (block == nullptr) return;
        std::memset(block, 1, 16 << 20);
        // Its middle: the first page may share a page with the heap's own bookkeeping.
        eligible = huge_page_eligible(static_cast<char*>(block) + (8 << 20));
        std::free(block);
    }).join();
    return eligible;
}

}  // namespace

// [allocator]: glibc's malloc itself; a sanitizer's allocator ignores mallopt.
TEST_CASE("a thread's reserved heap gives frame buffers memory eligible for huge pages",
          "[render3d][heap][allocator]") {
    if (!transparent_huge_pages_offered()) {
        WARN("transparent huge pages are off on this machine: nothing to check");
        return;
    }
    // Without the reservation the block would be a fresh mapping, eligible only where the
    // kernel makes every mapping so ("always"); that is not checked here, since mallopt is
    // process-wide and an earlier test of this process may have rendered.
    CHECK(eligible_after_reserving() == 1);
}

TEST_CASE("reserving twice on a thread, and on many threads, is harmless", "[render3d][heap]") {
    using quartic::render3d::detail::reserve_huge_page_heap;
    reserve_huge_page_heap();
    reserve_huge_page_heap();
    std::thread workers[4];
    for (auto& w : workers) w = std::thread([] { reserve_huge_page_heap(); });
    for (auto& w : workers) w.join();
    void* p = std::malloc(1 << 20);
    REQUIRE(p != nullptr);
    std::free(p);
}
