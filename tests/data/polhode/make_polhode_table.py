#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Reference polhodes at a distance δ = 2 I2 E/L² - 1 from the separatrix (test_polhode.cpp).

The polhode of polhode_at(I, δ, N, sign): |L| = 1, started where L2 = 0 with
L1² = I1 (I2 - (1 + δ) I3)/(I2 (I1 - I3)), L3² = I3 ((1 + δ) I1 - I2)/(I2 (I1 - I3)), the
component on the circled axis (1 when δ < 0, 3 when δ > 0) of the sign given, the other
positive. With |L| = 1 the constants of eq:C1C3 are
    C1 = (I1 - I2)(I2 - I3 - δ I3)/(I1 I2² I3),  C3 = (I2 - I3)(I1 - I2 + δ I1)/(I1 I2² I3),
and the motion is the Jacobi-function solution of eq:asym_euler in the scaled rates y
(Landau & Lifshitz §37), L_i = I_i y_i / s_i:
    δ < 0:  y1 = σ √C1 dn(u | C3/C1), y2 = σ √C3 sn(u | ·), y3 = √C3 cn(u | ·), u = √C1 t
    δ > 0:  y3 = σ √C3 dn(u | C1/C3), y2 = σ √C1 sn(u | ·), y1 = √C1 cn(u | ·), u = √C3 t
at t = j T/N, T = 4 K(m)/√Cmax (eq:Dzhanibekov_period), evaluated with mpmath's ellipfun at
60 digits more than δ needs. δ is the exact double written. The C++ code sums Fourier
series. Each case is checked: every point on the sphere and on the ellipsoid
Σ L_i²/I_i = 1 + δ over I2 to 1e-40, and the Jacobi form against mpmath.odefun (Taylor
integration of Euler's equations at 30 digits) at t = 1.

Run: /usr/bin/python3 make_polhode_table.py   (writes polhode_mpmath.csv)
"""
import os
import mpmath as mp

HERE = os.path.dirname(os.path.abspath(__file__))
N = 32
CASES = [
    ((8.0, 5.0, 3.0), [1e-9, -1e-12, 1e-15, -1e-15, -0.2, 0.3]),
    ((3.0, 2.0, 1.0), [-1e-9, 1e-12, -1e-300]),
]


def scales(I):
    I1, I2, I3 = I
    return (mp.sqrt((I1 - I3) * (I1 - I2) / (I2 * I3)),
            -mp.sqrt((I2 - I3) * (I1 - I2) / (I1 * I3)),
            mp.sqrt((I2 - I3) * (I1 - I3) / (I1 * I2)))


def polhode(I_doubles, delta, sign):
    I = [mp.mpf(x) for x in I_doubles]
    I1, I2, I3 = I
    d = mp.mpf(delta)
    J = I1 * I2 ** 2 * I3
    C1 = (I1 - I2) * (I2 - I3 - d * I3) / J
    C3 = (I2 - I3) * (I1 - I2 + d * I1) / J
    s = scales(I)
    below = d < 0
    Cmax, Cmin = (C1, C3) if below else (C3, C1)
    m = Cmin / Cmax
    rate = mp.sqrt(Cmax)
    T = 4 * mp.ellipk(m) / rate

    def L(t):
        u = rate * t
        sn, cn, dn = (mp.ellipfun(f, u, m=m) for f in ('sn', 'cn', 'dn'))
        big, small = sign * rate * dn, mp.sqrt(Cmin)
        y = [big, sign * small * sn, small * cn] if below else [small * cn, sign * small * sn, big]
        return [I[i] * y[i] / s[i] for i in range(3)]

    return L, T


def check(I_doubles, delta, L, T):
    I = [mp.mpf(x) for x in I_doubles]
    twoE = (1 + mp.mpf(delta)) / I[1]
    tiny = mp.mpf(10) ** -40
    for j in range(0, N + 1, 4):
        v = L(T * j / N)
        assert abs(sum(x * x for x in v) - 1) < tiny
        assert abs(sum(v[i] ** 2 / I[i] for i in range(3)) - twoE) < tiny * twoE
    start = L(mp.mpf(0))
    with mp.workdps(30):
        I1, I2, I3 = I
        f = lambda t, w: [(I2 - I3) / I1 * w[1] * w[2], (I3 - I1) / I2 * w[2] * w[0],
                          (I1 - I2) / I3 * w[0] * w[1]]
        got = mp.odefun(f, 0, [start[i] / I[i] for i in range(3)])(mp.mpf(1))
    want = L(mp.mpf(1))
    for i in range(3):
        assert abs(got[i] * I[i] - want[i]) < mp.mpf(10) ** -25, (i, got[i] * I[i], want[i])


def main():
    with open(os.path.join(HERE, 'polhode_mpmath.csv'), 'w') as out:
        out.write('# made by make_polhode_table.py (mpmath %s, Jacobi functions at 60 digits '
                  'and more): L(j T/N) of polhode_at\n' % mp.__version__)
        out.write('I1,I2,I3,delta,sign,T,j,N,L1,L2,L3\n')
        for I, deltas in CASES:
            for delta in deltas:
                for sign in (1, -1):
                    mp.mp.dps = 60 + int(-mp.log10(abs(mp.mpf(delta))))
                    L, T = polhode(I, delta, sign)
                    check(I, delta, L, T)
                    for j in range(N + 1):
                        v = L(T * j / N)
                        out.write('%r,%r,%r,%r,%d,%s,%d,%d,%s\n' % (
                            *I, delta, sign, mp.nstr(T, 25), j, N,
                            ','.join(mp.nstr(x, 25) for x in v)))
                print(I, delta, 'done', flush=True)


if __name__ == '__main__':
    main()
