// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The memory llvmpipe draws into, on transparent huge pages (docs/design.md §4, "What
// render3d measured here"): a frame's multisampled targets, the shaders LLVM compiles
// and the images are first touched in this thread's malloc heap, and in this virtual
// machine a first touch of a 4 KiB page costs more than drawing it.

namespace quartic::render3d::detail {

// On a thread's first call (later calls do nothing): once per process, malloc takes
// blocks up to 32 MiB from its heaps rather than from fresh mappings and keeps up to
// 64 MiB free at a heap's top (M_MMAP_THRESHOLD, M_TRIM_THRESHOLD); then 30 MiB of this
// thread's heap is advised MADV_HUGEPAGE and freed, so that the allocations that reuse
// it are mapped 2 MiB at a time. Hints only: where the kernel or the allocator ignores
// them (no THP, a sanitizer's allocator), nothing changes but the speed.
void reserve_huge_page_heap();

}  // namespace quartic::render3d::detail
