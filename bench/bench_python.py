# SPDX-License-Identifier: BSD-3-Clause
"""The Python module against what a SciPy user writes (`make bench`; a benchmark, not a
test): q(t) of the (+1,+1) archetype at epsilon = 0.5 on 10^6 times in [0, 100],
quartic.solve(..., rk4=False) against sqrt(A1) * cn(Omega_L t, k^2) from
scipy.special.ellipj (the canonical start of class 1, x(0) = sqrt(A1): eq:spectral_osc),
in one process. Prints the median of REPEATS runs of each, their ratio and the largest
difference. PYTHONPATH=build/python /usr/bin/python3 bench/bench_python.py"""
import statistics
import sys
import time

import numpy as np
import quartic
from scipy.special import ellipj

REPEATS = 7
EQUATION = dict(sigma=1, gamma=1, epsilon=0.5)
T = np.linspace(0, 100, 10**6)


def median_seconds(run):
    times = []
    for _ in range(REPEATS):
        start = time.perf_counter()
        result = run()
        times.append(time.perf_counter() - start)
    return statistics.median(times), result


def main():
    p = quartic.params(**EQUATION)
    ours, q = median_seconds(lambda: quartic.solve(**EQUATION, t=T, rk4=False)["q_spectral"])
    theirs, cn = median_seconds(lambda: np.sqrt(p["A1"]) * ellipj(p["Omega_L"] * T, p["k"] ** 2)[1])
    with_rk4, _ = median_seconds(lambda: quartic.solve(**EQUATION, t=T)["q_spectral"])
    diff = float(np.abs(q - cn).max())
    print(f"10^6 times in [0, 100], median of {REPEATS}:")
    print(f"  quartic.solve(rk4=False)        {ours * 1e3:8.1f} ms")
    print(f"  quartic.solve (with RK4)        {with_rk4 * 1e3:8.1f} ms")
    print(f"  scipy.special.ellipj (cn)       {theirs * 1e3:8.1f} ms")
    print(f"  ellipj / solve(rk4=False)       {theirs / ours:8.1f}x (target >= 10x)")
    print(f"  max |series - sqrt(A1) cn|      {diff:8.2e} (target <= 1e-13)")
    return 0 if theirs / ours >= 10 and diff <= 1e-13 else 1


if __name__ == "__main__":
    sys.exit(main())
