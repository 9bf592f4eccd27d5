# SPDX-License-Identifier: BSD-3-Clause
"""No reference leak: 10^5 calls of params and of solve (small arrays in and out) leave
the resident memory flat (docs/design.md §3, "The Python module"). One leaked 3-element
array a call would be 10^5 × 120 bytes, 12 MB."""
import os

import numpy as np
import quartic

CALLS = 100_000
BOUND = 2 * 1024 * 1024  # bytes of growth allowed (allocator noise)


def resident_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def calls(n, t):
    for _ in range(n):
        quartic.params(sigma=1, gamma=-1, epsilon=-0.25)
        quartic.solve(c4=1, c2=-1, energy=-0.1, t=t, dt=0.1)


def test_memory_stays_flat_over_many_calls():
    t = np.array([0.0, 0.5, 1.0])
    calls(10_000, t)  # warm-up: caches, the allocator's arenas
    before = resident_bytes()
    calls(CALLS, t)
    growth = resident_bytes() - before
    assert growth < BOUND, f"resident memory grew by {growth} bytes over {CALLS} calls"
