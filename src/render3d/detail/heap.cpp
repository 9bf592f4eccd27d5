// SPDX-License-Identifier: BSD-3-Clause
#include "render3d/detail/heap.hpp"

#include <malloc.h>
#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <mutex>

namespace quartic::render3d::detail {
namespace {

// Under the 32 MiB that glibc allows for M_MMAP_THRESHOLD, so that it comes from the heap.
constexpr std::size_t huge_heap_bytes = std::size_t{30} << 20;

}  // namespace

void reserve_huge_page_heap() {
    thread_local bool reserved = false;
    if (reserved) return;
    reserved = true;
    static std::once_flag settings;
    // mallopt takes the main arena's lock; other threads' malloc reads the two thresholds
    // as plain words, and either value is a valid one.
    std::call_once(settings, [] {
        ::mallopt(M_MMAP_THRESHOLD, 32 << 20);  // NOLINT(concurrency-mt-unsafe): see above
        ::mallopt(M_TRIM_THRESHOLD, 64 << 20);  // NOLINT(concurrency-mt-unsafe): see above
    });
#ifdef MADV_HUGEPAGE
    void* block = std::malloc(huge_heap_bytes);  // never written: no page is touched
    if (block == nullptr) return;
    constexpr std::uintptr_t page = 4096;
    const auto at = reinterpret_cast<std::uintptr_t>(block);
    const std::uintptr_t begin = (at + page - 1) & ~(page - 1);
    const std::uintptr_t end = (at + huge_heap_bytes) & ~(page - 1);
    ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
    std::free(block);
#endif
}

}  // namespace quartic::render3d::detail
