#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Reference attitudes of torque-free rigid bodies (test_attitude.cpp).

Euler's equations I dω/dt = (Iω) × ω (Landau & Lifshitz §36) together with the
orientation quaternion q (body -> inertial, v_inertial = q v_body q*),
dq/dt = ½ q ⊗ (0, ω), are integrated with mpmath.odefun (Taylor series) at 30 digits,
forward for t >= 0 and, time-reversed, for t < 0, from q(0) = 1: the table's R(t) is the
rotation carrying the body frame at t to the body frame at t = 0 (any other inertial
frame R0 gives R0 · R(t)). Nothing here uses Euler angles or a Fourier series.

Each integration is checked: |q| = 1 to 1e-25, and the angular momentum fixed in the
inertial frame, R(t) I ω(t) = I ω(0), to 1e-25 of |L| (which holds only if ω and q are
both right).
The moments are in the order a user would give them and ω(0) is an exact double.

Run: /usr/bin/python3 make_attitude_table.py   (writes attitude_mpmath.csv)
"""
import os
import mpmath as mp

mp.mp.dps = 30
HERE = os.path.dirname(os.path.abspath(__file__))


def scales(I):
    """y_i = s_i ω_i for sorted I1 > I2 > I3 (the paper's eq:asym_euler)."""
    I1, I2, I3 = I
    return (mp.sqrt((I1 - I3) * (I1 - I2) / (I2 * I3)),
            -mp.sqrt((I2 - I3) * (I1 - I2) / (I1 * I3)),
            mp.sqrt((I2 - I3) * (I1 - I3) / (I1 * I2)))


def omega_from_y(I_user, y_sorted):
    """ω in the user's order, each an exact double, from scaled rates of the sorted body."""
    order = sorted(range(3), key=lambda i: -I_user[i])
    s = scales([mp.mpf(I_user[i]) for i in order])
    w = [0.0] * 3
    for p in range(3):
        w[order[p]] = float(mp.mpf(y_sorted[p]) / s[p])
    return w


def C1_C3(I_user, w):
    order = sorted(range(3), key=lambda i: -I_user[i])
    I1, I2, I3 = [mp.mpf(I_user[i]) for i in order]
    I = [mp.mpf(x) for x in I_user]
    w = [mp.mpf(x) for x in w]
    E = sum(I[i] * w[i] ** 2 for i in range(3)) / 2
    L2 = sum((I[i] * w[i]) ** 2 for i in range(3))
    return ((I1 - I2) / (I1 * I2 * I3) * (L2 - 2 * E * I3),
            (I2 - I3) / (I1 * I2 * I3) * (2 * E * I1 - L2))


def period(I_user, w):
    """The period of ω(t): eq:Dzhanibekov_period, or 2π/|Ω| for a symmetric top (column
    T, which sets the sample times; 10 on the separatrix)."""
    I = sorted(I_user, reverse=True)
    if I[0] == I[1] or I[1] == I[2]:
        s = 2 if I[0] == I[1] else 0  # the odd moment, sorted index
        Is = mp.mpf(I[s])
        Ip = mp.mpf(I[1])
        ws = [w[i] for i in range(3) if I_user[i] == I[s]][0]
        return 2 * mp.pi / abs((Ip - Is) * ws / Ip)
    C1, C3 = C1_C3(I_user, w)
    lo, hi = min(C1, C3), max(C1, C3)
    if lo == hi:
        return mp.mpf(10)  # the separatrix: no period; times over [-5.5, 21]
    return 4 * mp.ellipk(lo / hi) / mp.sqrt(hi)


def rhs(I):
    I1, I2, I3 = I

    def f(t, s):
        w1, w2, w3, qw, qx, qy, qz = s
        return [(I2 - I3) / I1 * w2 * w3, (I3 - I1) / I2 * w3 * w1, (I1 - I2) / I3 * w1 * w2,
                -(qx * w1 + qy * w2 + qz * w3) / 2,
                (qw * w1 + qy * w3 - qz * w2) / 2,
                (qw * w2 + qz * w1 - qx * w3) / 2,
                (qw * w3 + qx * w2 - qy * w1) / 2]
    return f


def rotation(q):
    w, x, y, z = q
    n = mp.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / n, x / n, y / n, z / n
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]


def solve(I_user, w0, times):
    I = [mp.mpf(x) for x in I_user]
    s0 = [mp.mpf(x) for x in w0] + [mp.mpf(1), mp.mpf(0), mp.mpf(0), mp.mpf(0)]
    f = rhs(I)
    forward = mp.odefun(f, 0, s0)
    backward = mp.odefun(lambda t, s: [-d for d in f(-t, s)], 0, s0)
    L0 = [I[i] * s0[i] for i in range(3)]
    Lnorm = mp.sqrt(sum(x * x for x in L0))
    tiny = mp.mpf(10) ** -25
    out = []
    for t in times:
        s = forward(t) if t >= 0 else backward(-t)
        w, q = s[:3], s[3:]
        assert abs(mp.sqrt(sum(x * x for x in q)) - 1) < tiny
        R = rotation(q)
        L = [I[i] * w[i] for i in range(3)]
        for i in range(3):
            assert abs(sum(R[i][j] * L[j] for j in range(3)) - L0[i]) < tiny * Lnorm, (t, i)
        out.append((w, R))
    return out


def cases():
    yield 'generic_ordered', (3.0, 2.0, 1.0), (1.0, 0.5, -0.7)
    yield 'generic_unordered', (1.0, 5.0, 2.5), (0.3, -1.2, 0.8)
    yield 'minor_axis_circled', (8.0, 5.0, 3.0), (0.1, 0.4, 1.2)
    yield 'minor_axis_circled_reflected', (5.0, 8.0, 3.0), (0.4, 0.1, 1.2)
    for name, I, ratio in (('near_separatrix_C1_gt', (1.5, 4.0, 2.5), 1 + mp.mpf('1e-4')),
                           ('near_separatrix_C3_gt', (7.0, 2.0, 4.0), 1 - mp.mpf('1e-4')),
                           ('near_separatrix_1e-6_C1_gt', (2.5, 1.5, 4.0), 1 + mp.mpf('1e-6')),
                           ('near_separatrix_1e-6_C3_gt', (8.0, 5.0, 3.0), 1 - mp.mpf('1e-6'))):
        y1, y2 = mp.mpf('0.6'), mp.mpf('0.5')
        y3 = mp.sqrt((y1 ** 2 + y2 ** 2) / ratio - y2 ** 2)
        yield name, I, omega_from_y(I, (y1, y2, y3))
    yield 'symmetric_prolate', (2.0, 2.0, 1.0), (0.3, -0.4, 1.5)
    # C1 = C3 exactly in doubles: the scalings of (8, 5, 3) are powers of two, so
    # y = (0.6, 0.8, 0.6) is exact; once as given, once with the frame reflected.
    yield 'separatrix', (8.0, 5.0, 3.0), omega_from_y((8.0, 5.0, 3.0), (0.6, 0.8, 0.6))
    yield 'separatrix_reflected', (5.0, 8.0, 3.0), omega_from_y((5.0, 8.0, 3.0), (0.6, 0.8, 0.6))


def main():
    with open(os.path.join(HERE, 'attitude_mpmath.csv'), 'w') as out:
        out.write('# made by make_attitude_table.py (mpmath %s, %d digits): R(t) carries the '
                  'body frame at t to the body frame at 0\n' % (mp.__version__, mp.mp.dps))
        out.write('case,I1,I2,I3,w1_0,w2_0,w3_0,T,t,w1,w2,w3,'
                  'r11,r12,r13,r21,r22,r23,r31,r32,r33\n')
        for name, I, w0 in cases():
            T = period(I, w0)
            times = [float(T * mp.mpf(x)) for x in ('-0.55', '0.3', '0.8', '1.45', '2.1')]
            for t, (w, R) in zip(times, solve(I, w0, times)):
                out.write('%s,%r,%r,%r,%r,%r,%r,%s,%r,%s,%s\n' % (
                    name, *I, *w0, mp.nstr(T, 20), t, ','.join(mp.nstr(x, 22) for x in w),
                    ','.join(mp.nstr(R[i][j], 22) for i in range(3) for j in range(3))))
            out.flush()
            print(name, 'done', flush=True)


if __name__ == '__main__':
    main()
