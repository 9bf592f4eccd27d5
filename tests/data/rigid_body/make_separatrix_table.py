#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Reference angular velocities beside the Dzhanibekov separatrix (test_rigid_body.cpp).

Bodies whose 1 - Cmin/Cmax lies between 1e-300 and order one, most of them started on the
plateau (ω mostly along the intermediate axis), where the intermediate rate is nearly
constant for most of a period and the other two pass through zero. The motion is the
Jacobi-function solution of eq:asym_euler in the scaled rates y (Landau & Lifshitz §37),
with the phase placed on the state:
    C1 > C3:  y1 = σ √C1 dn(u | C3/C1), y2 = σ √C3 sn(u | ·), y3 = √C3 cn(u | ·), u = √C1 t + u0
    C3 > C1:  y3 = σ √C3 dn(u | C1/C3), y2 = σ √C1 sn(u | ·), y1 = √C1 cn(u | ·), u = √C3 t + u0
(σ the sign of the even_dc rate, u0 = F(am0 | m) with am0 = atan2(σ y2(0), y_odd(0))),
evaluated with mpmath's ellipfun and ellipf at 40 digits more than the distance to the
separatrix needs (mp.dps = 60 + digits of 1/(1 - Cmin/Cmax)). The C++ code sums Fourier
series instead. Each case is cross-checked: the Jacobi form reproduces ω(0), conserves E
and L², and agrees with mpmath.odefun (Taylor integration of Euler's equations at 30
digits) at t = 1.5 to 1e-25.

The moments are in the order a user would give them and ω(0) is an exact double; times
are exact doubles (fractions of the period T = 4 K(m)/√Cmax, rounded), and the first case
includes t = 51.460030839307585, the spacecraft command's example.

Run: /usr/bin/python3 make_separatrix_table.py   (writes separatrix_mpmath.csv)
"""
import os
import mpmath as mp

HERE = os.path.dirname(os.path.abspath(__file__))
FRACTIONS = ['-0.55', '0', '0.125', '0.2', '0.23', '0.24', '0.25', '0.26', '0.3', '0.5',
             '0.74', '0.76', '0.8', '1', '1.45', '2.1']


def cases():
    # 1 - C3/C1 = 2e-12: the spacecraft command's example (--inertia 3,2,1
    # --omega 1e-6,1,1e-6); at t = T/2 = 51.46..., ω ≈ (1e-6, -1, -1e-6).
    yield 'plateau_2e-12', (3.0, 2.0, 1.0), (1e-6, 1.0, 1e-6), [51.460030839307585]
    # C3 > C1 at 1e-12, the moments given in an odd order (a reflected frame).
    yield 'plateau_C3_gt_1e-12', (1.0, 2.0, 3.0), (2e-6, -0.7, 1e-6), []
    # Farther in: 1 - C3/C1 ~ 1e-24, 1e-100, and k'^2 ~ 1e-300 (near the smallest
    # normal double, where the schema's bodies end).
    yield 'plateau_1e-24', (8.0, 5.0, 3.0), (1e-12, 1.5, 1.5e-12), []
    yield 'plateau_C3_gt_1e-100', (3.0, 2.0, 1.0), (1e-50, 1.0, 3e-50), []
    yield 'plateau_1e-300', (3.0, 2.0, 1.0), (2e-150, 1.0, 1e-150), []
    # Away from the plateau: moderately close, and far from the separatrix.
    yield 'moderate_1e-3', (3.0, 2.0, 1.0), (0.02, 1.0, 0.02), []
    yield 'generic', (3.0, 2.0, 1.0), (1.0, 0.5, -0.7), []
    # Near a steady spin about the major axis (the intermediate rate stays small).
    yield 'near_major_spin', (3.0, 2.0, 1.0), (1.0, 1e-7, 2e-7), []


def sorted_axes(I_user):
    return sorted(range(3), key=lambda i: -I_user[i])  # order[p] = user axis of principal p


def scales(I):
    """y_i = s_i ω_i for sorted I1 > I2 > I3 (eq:asym_euler)."""
    I1, I2, I3 = I
    return (mp.sqrt((I1 - I3) * (I1 - I2) / (I2 * I3)),
            -mp.sqrt((I2 - I3) * (I1 - I2) / (I1 * I3)),
            mp.sqrt((I2 - I3) * (I1 - I3) / (I1 * I2)))


def parity(order):
    """+1 when sorting is an even permutation of the user's axes, -1 when odd (the
    principal frame is then reflected and carries -ω, as ω is a pseudovector)."""
    inversions = sum(1 for a in range(3) for b in range(a + 1, 3) if order[a] > order[b])
    return -1 if inversions % 2 else 1


def jacobi_motion(I_user, w0):
    """ω(t) in the user's order as a function of an mpf t, and the period."""
    order = sorted_axes(I_user)
    h = parity(order)
    I = [mp.mpf(I_user[i]) for i in order]
    s = scales(I)
    y0 = [h * s[p] * mp.mpf(w0[order[p]]) for p in range(3)]
    C1, C3 = y0[0] ** 2 + y0[1] ** 2, y0[1] ** 2 + y0[2] ** 2
    one = C1 > C3
    even, odd = (0, 2) if one else (2, 0)
    Cmax, Cmin = (C1, C3) if one else (C3, C1)
    m = Cmin / Cmax
    sigma = mp.sign(y0[even])
    am0 = mp.atan2(sigma * y0[1], y0[odd])
    u0 = mp.ellipf(am0, m)
    rate = mp.sqrt(Cmax)

    def omega(t):
        u = rate * t + u0
        y = [None] * 3
        y[even] = sigma * rate * mp.ellipfun('dn', u, m=m)
        y[1] = sigma * mp.sqrt(Cmin) * mp.ellipfun('sn', u, m=m)
        y[odd] = mp.sqrt(Cmin) * mp.ellipfun('cn', u, m=m)
        w = [None] * 3
        for p in range(3):
            w[order[p]] = h * y[p] / s[p]
        return w

    return omega, 4 * mp.ellipk(m) / rate, 1 - m


def invariants(I, w):
    return (sum(I[i] * w[i] ** 2 for i in range(3)) / 2, sum((I[i] * w[i]) ** 2 for i in range(3)))


def cross_check(I_user, w0, omega):
    I = [mp.mpf(x) for x in I_user]
    w = omega(mp.mpf(0))
    for i in range(3):
        assert abs(w[i] - w0[i]) <= mp.mpf(10) ** -35 * max(abs(x) for x in w0), (i, w[i], w0[i])
    E0, L0 = invariants(I, [mp.mpf(x) for x in w0])
    for t in (mp.mpf('0.7'), mp.mpf('13.3')):
        E, L2 = invariants(I, omega(t))
        assert abs(E - E0) < mp.mpf(10) ** -35 * E0 and abs(L2 - L0) < mp.mpf(10) ** -35 * L0
    with mp.workdps(30):
        I1, I2, I3 = I
        f = lambda t, v: [(I2 - I3) / I1 * v[1] * v[2], (I3 - I1) / I2 * v[2] * v[0],
                          (I1 - I2) / I3 * v[0] * v[1]]
        got = mp.odefun(f, 0, [mp.mpf(x) for x in w0])(mp.mpf('1.5'))
    want = omega(mp.mpf('1.5'))
    scale = max(abs(x) for x in want)
    for i in range(3):
        assert abs(got[i] - want[i]) < mp.mpf(10) ** -25 * scale, (i, got[i], want[i])


def main():
    with open(os.path.join(HERE, 'separatrix_mpmath.csv'), 'w') as out:
        out.write('# made by make_separatrix_table.py (mpmath %s, Jacobi functions at 60 digits '
                  'and more)\n' % mp.__version__)
        out.write('case,I1,I2,I3,w1_0,w2_0,w3_0,gap,T,t,w1,w2,w3\n')
        for name, I, w0, extra in cases():
            mp.mp.dps = 700  # enough for every gap here, to size the working precision
            omega, T, gap = jacobi_motion(I, w0)
            mp.mp.dps = 60 + int(-mp.log10(gap)) + 1
            omega, T, gap = jacobi_motion(I, w0)
            cross_check(I, w0, omega)
            times = sorted({float(T * mp.mpf(f)) for f in FRACTIONS} | set(extra))
            for t in times:
                w = omega(mp.mpf(t))
                out.write('%s,%r,%r,%r,%r,%r,%r,%s,%s,%r,%s\n' % (
                    name, *I, *w0, mp.nstr(gap, 20), mp.nstr(T, 25), t,
                    ','.join(mp.nstr(x, 25) for x in w)))
            print(name, 'done', flush=True)


if __name__ == '__main__':
    main()
