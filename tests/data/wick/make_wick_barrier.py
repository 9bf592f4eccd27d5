#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""The image of (+1,-1) at eps = -1/2 + 1e-13, inside one well 1e-13 above its bottom
(test_wick.cpp, "an image that lingers at its barrier top").

Its image is the bounce on (-1,+1) at +eps' = 1/2 - 1e-13, 1e-13 below the barrier top
Q = 1: it starts at Q0 = sqrt(1 + sqrt(1 - 2 eps')) = 1 + 2.2e-7 and lingers there before
it runs away. Q(tau) comes from make_wick_table.py's route (mpmath's ellipfun at the
complex argument i Omega_L tau), and each row is checked against mpmath.odefun of the
image equation; tau* = K'/Omega_L as there. eps and every tau = fraction * tau* are the
exact doubles written (17 digits); the values carry 25.

Run: /usr/bin/python3 make_wick_barrier.py > wick_barrier.csv
"""
import os
import sys

import mpmath as mp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import make_wick_table as table  # noqa: E402

EPS = -0.4999999999999
FRACTIONS = ["0.1", "0.3", "0.5", "0.6", "0.7", "0.8", "0.9"]


def main():
    mp.mp.dps = 50
    q, ts, _, parity, _ = table.real_motion(1, -1, EPS)
    f = lambda tau: table.image(q, parity, tau)
    start = f(0)
    print("# The image of (+1,-1) at eps = -1/2 + 1e-13 (make_wick_barrier.py)")
    print("epsilon,tau_star,fraction,tau,image")
    for fr in FRACTIONS:
        tau = float(mp.mpf(fr) * ts)
        value = f(mp.mpf(tau))
        table.cross_check(1, -1, EPS, parity, f, start, mp.mpf(tau))
        print(",".join([table.g17(EPS), mp.nstr(ts, 25), fr, table.g17(tau),
                        mp.nstr(value, 25)]))


if __name__ == "__main__":
    main()
