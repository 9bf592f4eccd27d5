#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Reference attitudes beside the Dzhanibekov separatrix (test_attitude.cpp).

The bodies of ../rigid_body/make_separatrix_table.py started on the plateau, at
1 - Cmin/Cmax from 2e-12 to 1e-24. ω(t) is that script's Jacobi-function motion; the
attitude is built from it as Landau & Lifshitz §35 and §37 define it: the inertial Z axis
along L, the body's reference axis a (the odd stable one), the line of nodes
N = n × e_a/|n × e_a| (n = L/|L| in the body), and the precession angle φ from X to N
with dφ/dt = |L| (I_b ω_b² + I_c ω_c²)/(I_b² ω_b² + I_c² ω_c²) (eq. 37.15 relabelled),
integrated by mpmath.quad (Gauss-Legendre over pieces of one time unit, one period
P = T/2 of the rate once and its multiples added). Then R(t) = R_Z(φ) [N; n × N; n] carries
body to inertial coordinates, and the table's R_mp(t) = R(0)ᵀ R(t) carries the body
frame at t to the body frame at 0, the frame-free quantity of attitude_mpmath.csv.

Each case is cross-checked against mpmath.odefun (Taylor integration of Euler's
equations with the quaternion, dq/dt = ½ q ⊗ (0, ω), at 30 digits) at t = 1.5 to 1e-25:
the construction is that of the ODE, so the table's long times rest on the Jacobi
functions and quad alone.

Run: /usr/bin/python3 make_separatrix_attitude_table.py
     (writes separatrix_attitude_mpmath.csv)
"""
import os
import sys
import mpmath as mp

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', 'rigid_body'))
from make_separatrix_table import jacobi_motion, sorted_axes  # noqa: E402

FRACTIONS = ['-0.55', '0.24', '0.3', '0.5', '0.8', '1.45', '2.1']


def cases():
    yield 'plateau_2e-12', (3.0, 2.0, 1.0), (1e-6, 1.0, 1e-6), [51.460030839307585]
    yield 'plateau_C3_gt_1e-12', (1.0, 2.0, 3.0), (2e-6, -0.7, 1e-6), []
    yield 'plateau_1e-24', (8.0, 5.0, 3.0), (1e-12, 1.5, 1.5e-12), []


def cross(u, v):
    return [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]


def unit(v):
    n = mp.sqrt(sum(x * x for x in v))
    return [x / n for x in v]


class Attitude:
    def __init__(self, I_user, w0):
        self.I = [mp.mpf(x) for x in I_user]
        self.omega, self.T, gap = jacobi_motion(I_user, w0)
        order = sorted_axes(I_user)
        # The reference axis: the odd stable one, principal 3 when C1 > C3, else 1.
        w = [mp.mpf(x) for x in w0]
        E = sum(self.I[i] * w[i] ** 2 for i in range(3)) / 2
        L2 = sum((self.I[i] * w[i]) ** 2 for i in range(3))
        Ip = [self.I[i] for i in order]
        C1_gt = (Ip[0] - Ip[1]) * (L2 - 2 * E * Ip[2]) > (Ip[1] - Ip[2]) * (2 * E * Ip[0] - L2)
        self.a = order[2] if C1_gt else order[0]
        self.L = mp.sqrt(L2)
        self.P = self.T / 2
        self.period_phi = self.phi_within(self.P)
        self.R0 = self.rotation_at(mp.mpf(0), mp.mpf(0))

    def rate(self, t):
        w = self.omega(t)
        b, c = (self.a + 1) % 3, (self.a + 2) % 3
        I = self.I
        return self.L * (I[b] * w[b] ** 2 + I[c] * w[c] ** 2) / (
            (I[b] * w[b]) ** 2 + (I[c] * w[c]) ** 2)

    def phi_within(self, t):
        pieces = max(1, int(abs(t)) + 1)
        return mp.quad(self.rate, mp.linspace(0, t, pieces + 1), method='gauss-legendre')

    def phi(self, t):
        m = mp.floor(t / self.P)
        return m * self.period_phi + self.phi_within(t - m * self.P)

    def rotation_at(self, t, phi):
        """Body -> inertial at t: rows X, Y, Z in body coordinates (user order)."""
        w = self.omega(t)
        n = unit([self.I[i] * w[i] for i in range(3)])
        e_a = [mp.mpf(1) if i == self.a else mp.mpf(0) for i in range(3)]
        N = unit(cross(n, e_a))
        Y1 = cross(n, N)
        cp, sp = mp.cos(phi), mp.sin(phi)
        return [[cp * N[j] - sp * Y1[j] for j in range(3)],
                [sp * N[j] + cp * Y1[j] for j in range(3)], n]

    def relative(self, t):
        """R(0)ᵀ R(t): the body frame at t in the body frame at 0."""
        R = self.rotation_at(t, self.phi(t))
        return [[sum(self.R0[k][i] * R[k][j] for k in range(3)) for j in range(3)]
                for i in range(3)]


def quaternion_rotation(q):
    w, x, y, z = unit(q)
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]


def cross_check(I_user, w0, att):
    t = mp.mpf('1.5')
    want = att.relative(t)
    with mp.workdps(30):
        I1, I2, I3 = [mp.mpf(x) for x in I_user]

        def f(t, s):
            w1, w2, w3, qw, qx, qy, qz = s
            return [(I2 - I3) / I1 * w2 * w3, (I3 - I1) / I2 * w3 * w1,
                    (I1 - I2) / I3 * w1 * w2, -(qx * w1 + qy * w2 + qz * w3) / 2,
                    (qw * w1 + qy * w3 - qz * w2) / 2, (qw * w2 + qz * w1 - qx * w3) / 2,
                    (qw * w3 + qx * w2 - qy * w1) / 2]
        s = mp.odefun(f, 0, [mp.mpf(x) for x in w0] + [1, 0, 0, 0])(t)
        got = quaternion_rotation(s[3:])
    for i in range(3):
        for j in range(3):
            assert abs(got[i][j] - want[i][j]) < mp.mpf(10) ** -25, (i, j, got[i][j], want[i][j])


def main():
    with open(os.path.join(HERE, 'separatrix_attitude_mpmath.csv'), 'w') as out:
        out.write('# made by make_separatrix_attitude_table.py (mpmath %s, Jacobi functions and '
                  'quad at 60 digits and more): R(t) carries the body frame at t to the body '
                  'frame at 0\n' % mp.__version__)
        out.write('case,I1,I2,I3,w1_0,w2_0,w3_0,T,t,w1,w2,w3,'
                  'r11,r12,r13,r21,r22,r23,r31,r32,r33\n')
        for name, I, w0, extra in cases():
            mp.mp.dps = 700
            gap = jacobi_motion(I, w0)[2]
            mp.mp.dps = 60 + int(-mp.log10(gap)) + 1
            att = Attitude(I, w0)
            cross_check(I, w0, att)
            times = sorted({float(att.T * mp.mpf(f)) for f in FRACTIONS} | set(extra))
            for t in times:
                tm = mp.mpf(t)
                w, R = att.omega(tm), att.relative(tm)
                out.write('%s,%r,%r,%r,%r,%r,%r,%s,%r,%s,%s\n' % (
                    name, *I, *w0, mp.nstr(att.T, 20), t, ','.join(mp.nstr(x, 22) for x in w),
                    ','.join(mp.nstr(R[i][j], 22) for i in range(3) for j in range(3))))
            out.flush()
            print(name, 'done', flush=True)


if __name__ == '__main__':
    main()
