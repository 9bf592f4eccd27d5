#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Reference motions of U(x) = c4 x^4 + c2 x^2 for the RK4 tests (test_rk4.cpp).

Each case starts from the paper's canonical initial condition (Appendix B): class 1
(c4 > 0) at (sqrt(A1), 0), class 2 (c4 < 0) at (0, sqrt(2E)), with the nonzero
coordinate rounded to a double and E recomputed from it (column E is the nominal one). The exact motion is the
Jacobi-function solution (DLMF 22.13, 22.17):
  class 1, k < 1:  x = sqrt(A1) cn(Omega_L t | k^2)
  class 1, k > 1:  x = sqrt(A1) dn(k Omega_L t | 1/k^2)        (DLMF 22.17.3)
  class 2, k < 1:  x = sqrt(A1) sn(Omega_L t | k^2)
with A1,2 of eq:roots_physical and Omega_L, k of eq:spectral_scale. Every case is
cross-checked against mpmath.odefun (Taylor integration of x'' = -U'(x)) before it is
written. T is the paper's 4 Re K(k)/Omega_L; the rows cover ten periods.

Run: /usr/bin/python3 make_quartic_table.py > quartic_jacobi.csv
"""
import sys
import mpmath as mp

mp.mp.dps = 40


def amplitudes(c4, c2, E):
    s = mp.sqrt(c2 * c2 + 4 * c4 * E)
    return (-c2 + s) / (2 * c4), (-c2 - s) / (2 * c4)


def motion(c4, c2, E):
    """(x(t), v(t), T, k) of the canonical motion."""
    A1, A2 = amplitudes(c4, c2, E)
    zeta = mp.sqrt(2 * abs(c4))
    if c4 > 0:
        OmL = zeta * mp.sqrt(A1 - A2)
        k2 = A1 / (A1 - A2)
        a = mp.sqrt(A1)
        if k2 < 1:
            T = 4 * mp.ellipk(k2) / OmL
            x = lambda t: a * mp.ellipfun('cn', OmL * t, m=k2)
            v = lambda t: -a * OmL * mp.ellipfun('sn', OmL * t, m=k2) * mp.ellipfun('dn', OmL * t, m=k2)
        else:
            k = mp.sqrt(k2)
            T = 4 * mp.ellipk(1 / k2) / (k * OmL)
            m = 1 / k2
            x = lambda t: a * mp.ellipfun('dn', k * OmL * t, m=m)
            v = lambda t: -a * k * OmL * m * mp.ellipfun('sn', k * OmL * t, m=m) * mp.ellipfun('cn', k * OmL * t, m=m)
        return x, v, T, mp.sqrt(k2)
    OmL = zeta * mp.sqrt(A2)
    k2 = A1 / A2
    a = mp.sqrt(A1)
    T = 4 * mp.ellipk(k2) / OmL
    x = lambda t: a * mp.ellipfun('sn', OmL * t, m=k2)
    v = lambda t: a * OmL * mp.ellipfun('cn', OmL * t, m=k2) * mp.ellipfun('dn', OmL * t, m=k2)
    return x, v, T, mp.sqrt(k2)


def energy_for_k(c4, c2, k, bracket):
    """The energy in `bracket` whose modulus is k (near a separatrix)."""
    return mp.findroot(lambda E: motion(c4, c2, E)[3] - k, bracket, solver='anderson')


def exact_start_energy(c4, c2, E):
    """The energy of the canonical start state as the C++ side holds it: the nonzero
    coordinate rounded to a double (near a separatrix a 1e-16 change of the start
    moves the motion by ~1e-9 after ten periods)."""
    if c4 > 0:
        x0 = mp.mpf(float(mp.sqrt(amplitudes(c4, c2, E)[0])))
        return c4 * x0 ** 4 + c2 * x0 ** 2
    v0 = mp.mpf(float(mp.sqrt(2 * E)))
    return v0 ** 2 / 2


def cross_check(c4, c2, x, v, T):
    f = mp.odefun(lambda t, s: [s[1], -(4 * c4 * s[0] ** 3 + 2 * c2 * s[0])], 0, [x(0), v(0)])
    for t in (T / 7, T / 3, 2 * T + T / 5):
        xs, vs = f(t)
        assert abs(xs - x(t)) < mp.mpf(10) ** -25, (c4, c2, t, xs - x(t))
        assert abs(vs - v(t)) < mp.mpf(10) ** -25, (c4, c2, t, vs - v(t))


def cases():
    # (name, c4, c2, E); E is rounded to a double so the C++ side starts identically.
    yield 'p1p1', 0.5, 1.0, 1.0
    yield 'p1z0', 0.5, 0.0, 2.0
    yield 'p1m1_trapped', 0.5, -1.0, -0.25
    yield 'p1m1_crossing', 0.5, -1.0, 0.5
    yield 'm1p1', -0.5, 1.0, 0.25
    yield 'physical_trapped', 2.5, -3.0, -0.6
    yield 'physical_class2', -0.3, 2.0, 1.5
    # within 1e-3 of the separatrix modulus k = 1, on each side and in each archetype
    yield 'p1m1_trapped_near', 0.5, -1.0, float(energy_for_k(0.5, -1.0, 1 + 1e-3, (-0.1, -1e-12)))
    yield 'p1m1_crossing_near', 0.5, -1.0, float(energy_for_k(0.5, -1.0, 1 - 1e-3, (1e-12, 0.5)))
    yield 'm1p1_near', -0.5, 1.0, float(energy_for_k(-0.5, 1.0, 1 - 1e-3, (0.3, 0.5 - 1e-12)))


def main():
    out = sys.stdout
    out.write('# made by make_quartic_table.py (mpmath %s, %d digits)\n' % (mp.__version__, mp.mp.dps))
    out.write('case,c4,c2,E,k,T,t,x,v\n')
    for name, c4, c2, E in cases():
        c4m, c2m = mp.mpf(c4), mp.mpf(c2)
        Em = exact_start_energy(c4m, c2m, mp.mpf(E))
        x, v, T, k = motion(c4m, c2m, Em)
        cross_check(c4m, c2m, x, v, T)
        times = [T * j / 8 for j in range(81)] + [T * mp.mpf(j) / 13 + mp.mpf(1) / 3 for j in range(0, 130, 7)]
        for t in sorted(times):
            t = mp.mpf(float(t))  # the C++ side asks for this double time
            out.write('%s,%r,%r,%r,%s,%s,%s,%s,%s\n' % (
                name, c4, c2, E, mp.nstr(k, 20), mp.nstr(T, 20), repr(float(t)),
                mp.nstr(x(t), 20), mp.nstr(v(t), 20)))


if __name__ == '__main__':
    main()
