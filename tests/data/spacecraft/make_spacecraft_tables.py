#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Reference values for the spacecraft tests (tests/core/test_spacecraft_setup.cpp,
test_flip_timing.cpp), at 40 digits with mpmath.

normalized.csv: the paper's normalized spacecraft (Fig. 2): C3 < C1 with
    T = 4 K(k) / sqrt(C1),  k^2 = C3/C1           (eq:Dzhanibekov_period)
solved for k by mpmath.findroot; kp2 = 1 - k^2, and dT_dk = dT/dk there (to bound the
period a double k can realize: |T(k_double) - T| <= |dT/dk| * |k_double - k|).

flip.csv: the flip timing of the same family at distance delta = 1 - C3/C1 from the
separatrix: T, the flip interval T/2, and the plateau fraction for level 0.9,
    fraction = 1 - F(arcsin(level) | m) / K(m),  m = k^2 = 1 - delta,
the fraction of a period with |y2| >= level * max|y2| for y2 = sqrt(C3) sn(sqrt(C1) t | m)
(y2 rises monotonically from 0 to its top sqrt(C3) on a quarter period).

Run: /usr/bin/python3 make_spacecraft_tables.py   (writes both CSV files beside it)
"""
import os
import mpmath as mp

mp.mp.dps = 40
HERE = os.path.dirname(os.path.abspath(__file__))
LEVEL = mp.mpf('0.9')


def period(C1, m):
    return 4 * mp.ellipk(m) / mp.sqrt(C1)


def solve_k(C1, T):
    # K(m) is increasing in m = k^2; bisect-free: findroot on m in (0, 1) with the
    # parameter m' = 1 - m on a log scale, where K ~ ln(4/sqrt(m')).
    f = lambda x: period(C1, 1 - mp.exp(x)) - T
    x = mp.findroot(f, (mp.mpf(-60), mp.mpf(-1e-3)), solver='anderson')
    kp2 = mp.exp(x)
    return mp.sqrt(1 - kp2), kp2


def dT_dk(C1, k):
    # dK/dk = E/(k k'^2) - K/k (DLMF 19.4.1)
    m = k * k
    return 4 * (mp.ellipe(m) / (k * (1 - m)) - mp.ellipk(m) / k) / mp.sqrt(C1)


def normalized_rows():
    for C1 in (mp.mpf(1), mp.mpf('2.25')):
        for T in (8, 16, 32):
            Tm = mp.mpf(T) / mp.sqrt(C1) if C1 != 1 else mp.mpf(T)
            k, kp2 = solve_k(C1, Tm)
            assert abs(period(C1, k * k) - Tm) < mp.mpf(10) ** -30
            yield C1, Tm, k, kp2, dT_dk(C1, k)


def plateau_fraction(m):
    return 1 - mp.ellipf(mp.asin(LEVEL), m) / mp.ellipk(m)


def main():
    with open(os.path.join(HERE, 'normalized.csv'), 'w') as out:
        out.write('# made by make_spacecraft_tables.py (mpmath %s, %d digits): 4K(k)/sqrt(C1) = T\n'
                  % (mp.__version__, mp.mp.dps))
        out.write('C1,T,k,kp2,dT_dk\n')
        for C1, T, k, kp2, d in normalized_rows():
            out.write('%s,%s,%s,%s,%s\n' % (mp.nstr(C1, 25), mp.nstr(T, 25), mp.nstr(k, 25),
                                            mp.nstr(kp2, 25), mp.nstr(d, 20)))
    with open(os.path.join(HERE, 'flip.csv'), 'w') as out:
        out.write('# made by make_spacecraft_tables.py (mpmath %s, %d digits): C1 = 1, level 0.9\n'
                  % (mp.__version__, mp.mp.dps))
        out.write('delta,T,flip_interval,plateau_fraction\n')
        for e in ('0.5', '0.2', '0.05', '1e-2', '1e-3', '1e-4', '1e-5', '1e-6', '1e-7', '1e-8'):
            delta = mp.mpf(e)
            T = period(1, 1 - delta)
            out.write('%s,%s,%s,%s\n' % (e, mp.nstr(T, 25), mp.nstr(T / 2, 25),
                                         mp.nstr(plateau_fraction(1 - delta), 25)))


if __name__ == '__main__':
    main()
