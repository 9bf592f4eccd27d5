#include "plot/raster.hpp"

#include <sys/mman.h>

#include <cstddef>
#include <cstdint>

namespace quartic::plot {
namespace {

// madvise(MADV_HUGEPAGE) on the 2 MiB-aligned part of [p, p + bytes): transparent huge
// pages where the kernel offers them on request; a hint only, ignored where it fails.
void advise_huge_pages(void* p, std::size_t bytes)
{
#ifdef MADV_HUGEPAGE
    constexpr std::uintptr_t huge = std::uintptr_t{1} << 21;
    const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(p) + huge - 1) & ~(huge - 1);
    const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(huge - 1);
    if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
    (void)p;
    (void)bytes;
#endif
}

}  // namespace

Raster::Raster(int w, int h, std::uint32_t fill) : width(w), height(h)
{
    const std::size_t n = std::size_t(w) * std::size_t(h);
    pixels.reserve(n);
    advise_huge_pages(pixels.data(), n * sizeof(std::uint32_t));
    pixels.assign(n, fill);
}

}  // namespace quartic::plot
