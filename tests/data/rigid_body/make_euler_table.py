#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Reference angular velocities of torque-free rigid bodies (test_rigid_body.cpp).

Euler's equations I_i dω_i/dt = (I_j - I_k) ω_j ω_k (cyclic i, j, k), i.e.
I dω/dt = (Iω) × ω, are integrated with mpmath.odefun (Taylor series) at 30 digits,
forward for t >= 0 and, time-reversed, for t < 0. The moments are in the order a user
would give them (not sorted) and ω(0) is an exact double. Each integration is checked:
E = ½ Σ I ω² and L² = Σ I² ω² conserved to 1e-25, and the spacecraft cases (the
paper's y(0) = (1, 0, k), k rounded to a double, I = (8, 5, 3)) against the Jacobi-function solution in the
scaled rates of eq:asym_euler (Landau & Lifshitz §37):
    C1 > C3:  y1 = √C1 dn(√C1 t | C3/C1),  y2 = √C3 sn(...),  y3 = √C3 cn(...).
For those, k solves 4 K(k) = T (eq:Dzhanibekov_period with C1 = 1, C3 = k²); column T
is the period of the state as given (for T = 32 the double k is off by 2e-12 relative:
K is that ill-conditioned near k = 1).

Run: /usr/bin/python3 make_euler_table.py   (writes euler_mpmath.csv and spacecraft.csv)
"""
import os
import mpmath as mp

mp.mp.dps = 30
HERE = os.path.dirname(os.path.abspath(__file__))
# Moments whose scalings (eq:asym_euler) are exact in binary: y = (ω1, -ω2/2, ω3/2), so
# y(0) = (1, 0, k) is the exact double state ω(0) = (1, 0, 2k).
SPACECRAFT = (8.0, 5.0, 3.0)


def scales(I):
    """y_i = s_i ω_i for sorted I1 > I2 > I3 (eq:asym_euler)."""
    I1, I2, I3 = I
    return (mp.sqrt((I1 - I3) * (I1 - I2) / (I2 * I3)),
            -mp.sqrt((I2 - I3) * (I1 - I2) / (I1 * I3)),
            mp.sqrt((I2 - I3) * (I1 - I3) / (I1 * I2)))


def omega_from_y(I_user, y_sorted):
    """ω in the user's order, each an exact double, from scaled rates of the sorted body."""
    order = sorted(range(3), key=lambda i: -I_user[i])  # order[p] = user axis of principal p
    s = scales([mp.mpf(I_user[i]) for i in order])
    w = [0.0] * 3
    for p in range(3):
        w[order[p]] = float(mp.mpf(y_sorted[p]) / s[p])
    return w


def euler(I):
    I1, I2, I3 = I
    return lambda t, w: [(I2 - I3) / I1 * w[1] * w[2], (I3 - I1) / I2 * w[2] * w[0],
                         (I1 - I2) / I3 * w[0] * w[1]]


def invariants(I, w):
    return (sum(I[i] * w[i] ** 2 for i in range(3)) / 2, sum((I[i] * w[i]) ** 2 for i in range(3)))


def C1_C3(I_user, w):
    """eq:C1C3 for the sorted moments, at 30 digits."""
    order = sorted(range(3), key=lambda i: -I_user[i])
    I1, I2, I3 = [mp.mpf(I_user[i]) for i in order]
    E, L2 = invariants([mp.mpf(x) for x in I_user], [mp.mpf(x) for x in w])
    return ((I1 - I2) / (I1 * I2 * I3) * (L2 - 2 * E * I3),
            (I2 - I3) / (I1 * I2 * I3) * (2 * E * I1 - L2))


def period(C1, C3):
    """eq:Dzhanibekov_period; inf at the separatrix C1 = C3 (and for constant ω)."""
    lo, hi = min(C1, C3), max(C1, C3)
    if lo == hi:
        return mp.inf
    return 4 * mp.ellipk(lo / hi) / mp.sqrt(hi)


def solve(I_user, w0, times):
    I = [mp.mpf(x) for x in I_user]
    w = [mp.mpf(x) for x in w0]
    f = euler(I)
    forward = mp.odefun(f, 0, w)
    backward = mp.odefun(lambda t, s: [-d for d in f(-t, s)], 0, w)
    E0, L0 = invariants(I, w)
    out = []
    for t in times:
        wt = forward(t) if t >= 0 else backward(-t)
        E, L2 = invariants(I, wt)
        assert abs(E - E0) < mp.mpf(10) ** -25 * E0 and abs(L2 - L0) < mp.mpf(10) ** -25 * L0
        out.append(wt)
    return out


def sample_times(T):
    """Irregular times over [-T, 2T] (T = 10 when infinite), exact doubles."""
    if T == mp.inf:
        T = mp.mpf(10)
    return sorted({float(T * mp.mpf(j) / 17 + mp.mpf(j % 3) / 7) for j in range(-17, 35, 2)} | {0.0})


def cases():
    yield 'generic_ordered', (3.0, 2.0, 1.0), (1.0, 0.5, -0.7)
    yield 'generic_unordered', (1.0, 5.0, 2.5), (0.3, -1.2, 0.8)
    yield 'intermediate_first', (2.0, 3.0, 1.0), (-0.4, 0.9, 1.1)
    yield 'close_moments', (1.0, 1.001, 1.3), (0.7, 0.2, -0.5)
    # C1/C3 = 1 ± 1e-4, ω mostly along the intermediate axis (y1, y3 small).
    for name, I, ratio in (('near_separatrix_C1_gt', (1.5, 4.0, 2.5), 1 + mp.mpf('1e-4')),
                           ('near_separatrix_C3_gt', (2.0, 4.0, 7.0), 1 - mp.mpf('1e-4'))):
        y1, y2 = mp.mpf('0.1'), mp.mpf('1.0')
        C1 = y1 ** 2 + y2 ** 2
        y3 = mp.sqrt(C1 / ratio - y2 ** 2)
        yield name, I, omega_from_y(I, (y1, y2, y3))
    # Near the separatrix with every rate of order one: the terms of each axis's energy
    # are then ~1e4 to 1e6 times the energy itself.
    for name, I, ratio in (('near_separatrix_generic_C1_gt', (2.5, 1.5, 4.0), 1 + mp.mpf('1e-6')),
                           ('near_separatrix_generic_C3_gt', (7.0, 2.0, 4.0), 1 - mp.mpf('1e-5'))):
        y1, y2 = mp.mpf('0.6'), mp.mpf('0.5')
        y3 = mp.sqrt((y1 ** 2 + y2 ** 2) / ratio - y2 ** 2)
        yield name, I, omega_from_y(I, (y1, y2, y3))
    # C1 = C3 exactly in doubles: the scalings of SPACECRAFT are powers of two, so
    # y = (0.6, 0.8, 0.6) is exact; once as given, once with the frame reflected.
    yield 'separatrix', SPACECRAFT, omega_from_y(SPACECRAFT, (0.6, 0.8, 0.6))
    yield 'separatrix_reflected', (5.0, 8.0, 3.0), omega_from_y((5.0, 8.0, 3.0), (0.6, 0.8, 0.6))
    # Symmetric tops (two equal moments: prolate I1 = I2 > I3, oblate I1 > I2 = I3) and
    # a sphere.
    yield 'symmetric_prolate', (2.0, 2.0, 1.0), (0.3, -0.4, 1.5)
    yield 'symmetric_prolate_first', (1.0, 3.0, 3.0), (2.0, 0.5, -0.2)
    yield 'symmetric_oblate_middle', (1.5, 4.0, 1.5), (-0.6, 0.9, 0.25)
    yield 'sphere', (2.0, 2.0, 2.0), (0.1, -0.2, 0.3)
    for T, k in spacecraft():
        yield 'spacecraft_T%d' % T, SPACECRAFT, omega_from_y(SPACECRAFT, (1, 0, float(k)))


def spacecraft():
    for T in (8, 16, 32):
        k = mp.findroot(lambda k: 4 * mp.ellipk(k ** 2) - T, (mp.mpf('0.5'), 1 - mp.mpf('1e-20')),
                        solver='anderson')
        yield T, k


def check_jacobi(I_user, w0, times, values):
    """The spacecraft cases: y(0) = (√C1, 0, √C3) with C1 > C3, I sorted already."""
    s = scales([mp.mpf(x) for x in I_user])
    y0 = [s[i] * mp.mpf(w0[i]) for i in range(3)]
    C1, C3 = y0[0] ** 2 + y0[1] ** 2, y0[1] ** 2 + y0[2] ** 2
    m = C3 / C1
    for t, w in zip(times, values):
        u = mp.sqrt(C1) * t
        y = (mp.sqrt(C1) * mp.ellipfun('dn', u, m=m), mp.sqrt(C3) * mp.ellipfun('sn', u, m=m),
             mp.sqrt(C3) * mp.ellipfun('cn', u, m=m))
        for i in range(3):
            assert abs(y[i] - s[i] * w[i]) < mp.mpf(10) ** -22, (t, i, y[i] - s[i] * w[i])


def main():
    with open(os.path.join(HERE, 'euler_mpmath.csv'), 'w') as out:
        out.write('# made by make_euler_table.py (mpmath %s, %d digits)\n' % (mp.__version__, mp.mp.dps))
        out.write('case,I1,I2,I3,w1_0,w2_0,w3_0,C1_over_C3,T,t,w1,w2,w3\n')
        for name, I, w0 in cases():
            C1, C3 = C1_C3(I, w0)
            T = period(C1, C3)
            ratio = C1 / C3 if C3 != 0 else mp.inf
            times = sample_times(T)
            values = solve(I, w0, times)
            if name.startswith('spacecraft'):
                check_jacobi(I, w0, times, values)
            for t, w in zip(times, values):
                out.write('%s,%r,%r,%r,%r,%r,%r,%s,%s,%r,%s,%s,%s\n' % (
                    name, *I, *w0, mp.nstr(ratio, 20), mp.nstr(T, 20), t,
                    *(mp.nstr(x, 20) for x in w)))
    with open(os.path.join(HERE, 'spacecraft.csv'), 'w') as out:
        out.write('# made by make_euler_table.py: k with 4 K(k) = T (mpmath findroot)\n')
        out.write('T,k\n')
        for T, k in spacecraft():
            out.write('%d,%s\n' % (T, mp.nstr(k, 25)))


if __name__ == '__main__':
    main()
