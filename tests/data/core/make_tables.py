#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Reference tables for tests/core, computed with mpmath at 60 significant digits.

Every input is a double, written with repr() so that strtod reads back the same double,
and handed to mpmath unchanged (mpf(float) is exact): the references are the exact
mathematics at the exact inputs the C++ code receives. Outputs carry 25 digits.

The quartic U = c4 x^4 + c2 x^2, (dx/dt)^2 = 2E - 2U (eq:quartic_physical), its roots
(eq:roots_physical), spectral parameters (eq:spectral_scale, eq:spectral_params), the
Fourier coefficients in the nome form of the paper's Method (DLMF 22.11), and the
motions as Jacobi functions (eq:jacobi_sols), the motions from a state shifted by the
incomplete integral F computed here in mpmath. Each state's reference is checked to
reproduce its (x0, v0) at t = 0, and two of them against mpmath.odefun.

Run from anywhere: /usr/bin/python3 tests/data/core/make_tables.py
"""
import csv
import math
import os
from fractions import Fraction

import mpmath as mp

mp.mp.dps = 60
HERE = os.path.dirname(os.path.abspath(__file__))
DIGITS = 25


def fmt(v):
    """A reference value: 25 significant digits (strtod rounds it correctly)."""
    if isinstance(v, float):
        return repr(v)
    if isinstance(v, str):
        return v
    if v == mp.inf:
        return "inf"
    return mp.nstr(mp.mpf(v), DIGITS, min_fixed=-4, max_fixed=6)


def write(name, header, rows):
    with open(os.path.join(HERE, name), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(header)
        for r in rows:
            w.writerow([fmt(x) for x in r])
    print(f"{name}: {len(rows)} rows")


def close(a, b, rel):
    return abs(a - b) <= rel * max(abs(a), abs(b), mp.mpf(10) ** -50)


# ---------------------------------------------------------------- elliptic integrals

def exact_pair(k2):
    """(k2, 1 - k2) when both are doubles summing exactly to 1, else None."""
    kp2 = 1.0 - k2
    return (k2, kp2) if Fraction(k2) + Fraction(kp2) == 1 else None


def re_K(k2, kp2=None):
    """Re K(k). For k < 1, K = K(m = 1 - k'^2), from k'^2 alone when it is given (as
    complete_K promises); for m = k^2 > 1 also checked against K(1/k)/k (DLMF 19.7.3)."""
    if kp2 is not None and kp2 > 0:
        return mp.ellipk(1 - mp.mpf(kp2))
    m = mp.mpf(k2)
    if m < 1:
        return mp.ellipk(m)
    v = mp.re(mp.ellipk(m))
    assert close(v, mp.ellipk(1 / m) / mp.sqrt(m), mp.mpf(10) ** -45)
    return v


def K_prime(k2):
    """K'(k) = K(1 - m); for m > 1 the continuation K(sqrt(1 - 1/k^2))/k."""
    m = mp.mpf(k2)
    v = mp.ellipk(1 - m)
    if m > 1:
        assert close(v, mp.ellipk(1 - 1 / m) / mp.sqrt(m), mp.mpf(10) ** -45)
    return v


def elliptic_pairs():
    """(k2, kp2) pairs as a caller forms them from amplitudes: for k < 1 each one is
    used alone (K from kp2, K' from k2), so pairs rounded away from 1 are included;
    for k > 1 both enter Re K and the pairs are exact."""
    pairs = []
    for n in (60, 53, 40, 20, 8):
        small = 2.0 ** -n
        pairs += [(small, 1.0 - small), (1.0 - small, small)]
    for k2 in (0.1, 0.3, 0.5, 0.7, 0.9, 0.99):
        pairs.append((k2, 1.0 - k2))
    for k2 in (1 + 2.0 ** -52, 1 + 2.0 ** -40, 1 + 2.0 ** -20, 1.25, 1.5, 2.0, 4.0, 10.0,
               1e6, 2.0 ** 52):
        assert exact_pair(k2), k2
        pairs.append(exact_pair(k2))
    return pairs


def elliptic_table():
    rows = [(k2, kp2, re_K(k2, kp2), K_prime(k2)) for k2, kp2 in elliptic_pairs()]
    write("elliptic.csv", ["k2", "kp2", "K", "Kprime"], rows)


def ellipf_table():
    rows = []
    pairs = [p for p in elliptic_pairs() if p[1] > 0]
    for k2, kp2 in pairs:
        for phi in (-5.0, -3.0, -1.5707963267948966, -0.7, 0.0, 1e-8, 0.4, 1.2, 1.5707,
                    1.5707963267948966, 2.0, 3.14159, 3.141592653589793, 7.5):
            m = 1 - mp.mpf(kp2)  # F, like K, is formed from k'^2
            rows.append((phi, k2, kp2, mp.ellipf(mp.mpf(phi), m)))
    write("ellipf.csv", ["phi", "k2", "kp2", "F"], rows)


def ellipf_at_table():
    """F at points (s, c) given by their coordinates; the angle is atan2(s, c) exactly."""
    rows = []
    pts = [(0.6, 0.8), (0.6, -0.8), (-0.28, 0.96), (-0.28, -0.96), (1.0, 0.0), (-1.0, 0.0),
           (0.0, -1.0), (1.0, 1e-10), (1.0, -1e-10), (-1.0, 3e-13), (0.3, 0.9539392014169456)]
    for k2, kp2 in [(0.5, 0.5), (1.0 - 2.0 ** -36, 2.0 ** -36), (1.0 - 2.0 ** -60, 2.0 ** -60),
                    (2.0 ** -20, 1.0 - 2.0 ** -20)]:
        for s, c in pts:
            r = mp.sqrt(mp.mpf(s) ** 2 + mp.mpf(c) ** 2)
            phi = mp.atan2(mp.mpf(s) / r, mp.mpf(c) / r)
            rows.append((s, c, k2, kp2, mp.ellipf(phi, 1 - mp.mpf(kp2))))
    write("ellipf_at.csv", ["s", "c", "k2", "kp2", "F"], rows)


# ---------------------------------------------------------------- the quartic

class Orbit:
    """The bound motion of U = c4 x^4 + c2 x^2 at energy E (exact inputs)."""

    def __init__(self, c4, c2, E):
        self.c4, self.c2, self.E = mp.mpf(c4), mp.mpf(c2), mp.mpf(E)
        c4, c2, E = self.c4, self.c2, self.E
        if c4 == 0:
            self.kind = "harmonic"
            self.A1 = E / c2
            self.omega = mp.sqrt(2 * c2)
            self.T = 2 * mp.pi / self.omega
            self.Omega0 = self.omega
            return
        D = c2 ** 2 + 4 * c4 * E
        assert D > 0
        sD = mp.sqrt(D)
        self.A1 = (-c2 + sD) / (2 * c4)
        self.A2 = (-c2 - sD) / (2 * c4)
        self.zeta = mp.sqrt(2 * abs(c4))
        if c4 > 0:
            self.Omega_L = self.zeta * mp.sqrt(self.A1 - self.A2)
            self.k2 = self.A1 / (self.A1 - self.A2)
            self.kind = "odd_cos" if self.k2 < 1 else "even_dc"
        else:
            assert 0 < E and self.A1 < self.A2
            self.Omega_L = self.zeta * mp.sqrt(self.A2)
            self.k2 = self.A1 / self.A2
            self.kind = "odd_sin"
        self.K = re_K(self.k2)
        self.kappa = K_prime(self.k2)
        self.T = 4 * self.K / self.Omega_L
        self.Omega0 = 2 * mp.pi / self.T

    def regime(self):
        return {"odd_cos": "odd", "odd_sin": "odd"}.get(self.kind, self.kind)

    def one_minus_k(self):
        return 1 - mp.sqrt(self.k2) if self.kind != "harmonic" else mp.mpf(1)

    def dc(self):
        return self.Omega0 / self.zeta if self.kind == "even_dc" else mp.mpf(0)

    def coefficients(self, count=10):
        """(n, c_n) for the first `count` harmonics, in the nome form (DLMF 22.11)."""
        if self.kind == "harmonic":
            return [(1, mp.sqrt(self.A1))]
        pre = 4 * self.Omega0 / self.zeta
        if self.kind == "even_dc":
            q = mp.qfrom(m=1 / self.k2)
            return [(2 * n, pre * q ** n / (1 + q ** (2 * n))) for n in range(1, count + 1)]
        q = mp.qfrom(m=self.k2)
        sign = 1 if self.kind == "odd_cos" else -1
        return [(m, pre * q ** (mp.mpf(m) / 2) / (1 + sign * q ** m))
                for m in range(1, 2 * count, 2)]

    def check_hyperbolic_form(self):
        """The nome form equals the paper's 2Ω0/(ζ cosh(κ n Ω0/Ω_L)) (or sinh)."""
        if self.kind == "harmonic":
            return
        for n, c in self.coefficients():
            x = self.kappa * n * self.Omega0 / self.Omega_L
            h = mp.sinh(x) if self.kind == "odd_sin" else mp.cosh(x)
            assert close(c, 2 * self.Omega0 / (self.zeta * h), mp.mpf(10) ** -40)

    def canonical(self, t):
        """(x, v) from the paper's canonical start (eq:jacobi_sols)."""
        t = mp.mpf(t)
        a = mp.sqrt(self.A1)
        if self.kind == "harmonic":
            w = self.omega
            return a * mp.cos(w * t), -a * w * mp.sin(w * t)
        if self.kind == "even_dc":
            k = mp.sqrt(self.k2)
            m = 1 / self.k2
            u = k * self.Omega_L * t
            sn, cn, dn = (mp.ellipfun(f, u, m=m) for f in ("sn", "cn", "dn"))
            return a * dn, -a * m * sn * cn * k * self.Omega_L
        u = self.Omega_L * t
        sn, cn, dn = (mp.ellipfun(f, u, m=self.k2) for f in ("sn", "cn", "dn"))
        if self.kind == "odd_cos":
            return a * cn, -a * self.Omega_L * sn * dn
        return a * sn, a * self.Omega_L * cn * dn


def max_speed(c4, c2, E):
    """max |v| on the bound orbit at energy E: sqrt(2(E - min U)), the minimum of U on
    the orbit being the well bottom -c2^2/(4 c4) for (+1,-1) and U(0) = 0 otherwise."""
    c4, c2, E = mp.mpf(c4), mp.mpf(c2), mp.mpf(E)
    lowest = -c2 ** 2 / (4 * c4) if (c4 > 0 and c2 < 0) else mp.mpf(0)
    return mp.sqrt(2 * (E - lowest))


def state_energy(c4, c2, x0, v0):
    x0, v0 = mp.mpf(x0), mp.mpf(v0)
    return v0 ** 2 / 2 + mp.mpf(c4) * x0 ** 4 + mp.mpf(c2) * x0 ** 2


class StateMotion:
    """The motion through (x0, v0): x(t) = sign * canonical(t + shift)."""

    def __init__(self, c4, c2, x0, v0):
        self.x0, self.v0 = mp.mpf(x0), mp.mpf(v0)
        x0, v0 = self.x0, self.v0
        E = state_energy(c4, c2, x0, v0)
        self.separatrix = None
        if c4 != 0 and ((c4 > 0 and E == 0) or (c4 < 0 and mp.mpf(c2) ** 2 + 4 * mp.mpf(c4) * E == 0)):
            self.init_separatrix(mp.mpf(c4), mp.mpf(c2))
            return
        self.orbit = o = Orbit(c4, c2, E)
        self.sign = 1
        if o.kind == "harmonic":
            self.shift = mp.atan2(-v0 / o.omega, x0) / o.omega
        elif o.kind == "odd_cos":
            phi = mp.atan2(-mp.sign(v0) * mp.sqrt(o.A1 - x0 ** 2), x0)
            self.shift = mp.ellipf(phi, o.k2) / o.Omega_L
        elif o.kind == "odd_sin":
            phi = mp.atan2(x0, mp.sign(v0) * mp.sqrt(o.A1 - x0 ** 2))
            self.shift = mp.ellipf(phi, o.k2) / o.Omega_L
        else:
            # at a turning point (v0 = 0) either direction names the state
            self.sign = int(mp.sign(x0))
            direction = -1 if v0 < 0 else 1
            psi = mp.atan2(-self.sign * direction * mp.sqrt(o.A1 - x0 ** 2),
                           mp.sqrt(x0 ** 2 - o.A2))
            self.shift = mp.ellipf(psi, 1 / o.k2) / (mp.sqrt(o.k2) * o.Omega_L)
        self.check_start()

    def init_separatrix(self, c4, c2):
        x0, v0 = self.x0, self.v0
        self.zeta = mp.sqrt(2 * abs(c4))
        if c4 > 0:
            self.separatrix = "sech"
            self.a = mp.sqrt(-c2 / c4)
            self.Omega_L = mp.sqrt(2 * abs(c2))
            self.sign = int(mp.sign(x0))
            self.shift = -mp.sign(x0 * v0) * mp.acosh(self.a / abs(x0)) / self.Omega_L
        else:
            self.separatrix = "tanh"
            self.a = mp.sqrt(c2 / (2 * abs(c4)))
            self.Omega_L = mp.sqrt(c2)
            self.sign = int(mp.sign(v0))
            self.shift = mp.atanh(self.sign * x0 / self.a) / self.Omega_L
        self.check_start()

    def __call__(self, t):
        s = mp.mpf(t) + self.shift
        if self.separatrix == "sech":
            y = self.Omega_L * s
            x = self.a / mp.cosh(y)
            v = -self.a * self.Omega_L * mp.tanh(y) / mp.cosh(y)
        elif self.separatrix == "tanh":
            y = self.Omega_L * s
            x = self.a * mp.tanh(y)
            v = self.a * self.Omega_L / mp.cosh(y) ** 2
        else:
            x, v = self.orbit.canonical(s)
        return self.sign * x, self.sign * v

    def check_start(self):
        x, v = self(0)
        scale = max(abs(self.x0), abs(self.v0))
        assert abs(x - self.x0) < mp.mpf(10) ** -40 * scale, (x, self.x0)
        assert abs(v - self.v0) < mp.mpf(10) ** -40 * scale, (v, self.v0)


def check_against_odefun(c4, c2, x0, v0, t_end):
    """The shifted Jacobi reference agrees with a Taylor-series ODE solution."""
    m = StateMotion(c4, c2, x0, v0)
    c4, c2 = mp.mpf(c4), mp.mpf(c2)
    with mp.workdps(30):
        sol = mp.odefun(lambda t, y: [y[1], -4 * c4 * y[0] ** 3 - 2 * c2 * y[0]], 0,
                        [mp.mpf(x0), mp.mpf(v0)])
        for t in (t_end / 3, t_end):
            y = sol(t)
            x, v = m(t)
            assert abs(y[0] - x) < mp.mpf(10) ** -25 and abs(y[1] - v) < mp.mpf(10) ** -25


# ---------------------------------------------------------------- cases

def backbone(sigma, gamma):
    return sigma / 2.0, float(gamma)


def pred(x):
    return math.nextafter(x, -math.inf)


CANONICAL = [
    # label, c4, c2, E
    ("pp_1e-6", *backbone(1, 1), 1e-6), ("pp_0.1", *backbone(1, 1), 0.1),
    ("pp_1", *backbone(1, 1), 1.0), ("pp_10", *backbone(1, 1), 10.0),
    ("pp_1e3", *backbone(1, 1), 1e3),
    ("p0_1e-4", *backbone(1, 0), 1e-4), ("p0_1", *backbone(1, 0), 1.0),
    ("p0_100", *backbone(1, 0), 100.0),
    # (+1,-1) crossing the barrier; 1 - k ~ E/4 near the separatrix
    ("pm_4e-15", *backbone(1, -1), 4e-15), ("pm_4e-13", *backbone(1, -1), 4e-13),
    ("pm_4e-11", *backbone(1, -1), 4e-11), ("pm_4e-9", *backbone(1, -1), 4e-9),
    ("pm_1e-3", *backbone(1, -1), 1e-3), ("pm_0.1", *backbone(1, -1), 0.1),
    ("pm_1", *backbone(1, -1), 1.0), ("pm_10", *backbone(1, -1), 10.0),
    # (+1,-1) trapped in the right well; k - 1 ~ |E|/4 near the separatrix
    ("pm_-4e-15", *backbone(1, -1), -4e-15), ("pm_-4e-13", *backbone(1, -1), -4e-13),
    ("pm_-4e-11", *backbone(1, -1), -4e-11), ("pm_-4e-9", *backbone(1, -1), -4e-9),
    ("pm_-1e-3", *backbone(1, -1), -1e-3), ("pm_-0.1", *backbone(1, -1), -0.1),
    ("pm_-0.25", *backbone(1, -1), -0.25), ("pm_-0.4", *backbone(1, -1), -0.4),
    ("pm_-0.49", *backbone(1, -1), -0.49), ("pm_-0.4999", *backbone(1, -1), -0.4999),
    ("pm_-0.5+1e-12", *backbone(1, -1), -0.5 + 1e-12),
    # (-1,+1) inside the barriers; 1 - k ~ sqrt(1 - 2E): the double closest to 1/2 gives
    # 1 - k ~ 1e-8, the nearest a double energy can come to this separatrix
    ("mp_1e-6", *backbone(-1, 1), 1e-6), ("mp_0.05", *backbone(-1, 1), 0.05),
    ("mp_0.25", *backbone(-1, 1), 0.25), ("mp_0.4", *backbone(-1, 1), 0.4),
    ("mp_0.49", *backbone(-1, 1), 0.49), ("mp_0.5-1e-6", *backbone(-1, 1), 0.5 - 1e-6),
    ("mp_0.5-1e-12", *backbone(-1, 1), 0.5 - 1e-12),
    ("mp_0.5-4ulp", *backbone(-1, 1), 0.5 - 2.0 ** -52),
    ("mp_pred0.5", *backbone(-1, 1), pred(0.5)),
    # physical units
    ("phys_pm_1", 0.3, -2.1, 1.0), ("phys_pm_4e-11", 0.3, -2.1, 4e-11),
    ("phys_pm_-4e-11", 0.3, -2.1, -4e-11), ("phys_pm_-1", 0.3, -2.1, -1.0),
    ("phys_pm_-3.6", 0.3, -2.1, -3.6),
    ("phys_pp_0.5", 0.7, 1.3, 0.5), ("phys_pp_5", 0.7, 1.3, 5.0),
    ("phys_p0_0.8", 2.5, 0.0, 0.8),
    ("phys_mp_1", -0.3, 2.1, 1.0), ("phys_mp_3", -0.3, 2.1, 3.0),
    ("phys_mp_3.67", -0.3, 2.1, 3.67),
    ("phys_harm_0.9", 0.0, 1.7, 0.9),
]

# fractions of the period for the sample times (θ near 0 and π included)
FRACTIONS = [0.0, 1e-9, 0.013, 0.1, 0.25, 0.37, 0.5 - 1e-9, 0.5, 0.5 + 1e-7, 0.61, 0.75,
             0.9, 1 - 1e-6, 1.37, 2.6, -0.3, -1.8, 20.3]

STATES = [
    # label, c4, c2, x0, v0
    ("pp_a", *backbone(1, 1), 0.3, 0.7), ("pp_b", *backbone(1, 1), -1.1, -0.2),
    ("pp_c", *backbone(1, 1), 0.0, 1.5), ("pp_turn", *backbone(1, 1), 1.2, 0.0),
    ("pp_d", *backbone(1, 1), 0.999, -1e-9),
    ("p0_a", *backbone(1, 0), 0.5, -0.3),
    ("pm_cross_a", *backbone(1, -1), 0.2, 1.1), ("pm_cross_b", *backbone(1, -1), -1.5, 0.4),
    ("pm_cross_nearsep", *backbone(1, -1), 0.0, 6.324555320336759e-06),
    ("pm_cross_nearsep2", *backbone(1, -1), 1.3, None),  # v0 below: E ~ 4e-11
    ("pm_well_a", *backbone(1, -1), 1.2, 0.3), ("pm_well_left", *backbone(1, -1), -0.8, -0.1),
    ("pm_well_tiny", *backbone(1, -1), 1.0 + 1e-8, 0.0),
    ("pm_well_inner_turn", *backbone(1, -1), 0.5, 0.0),
    ("pm_well_outer_turn", *backbone(1, -1), -1.3, 0.0),
    ("pm_well_nearsep", *backbone(1, -1), 1.0, 1.0 - 2e-11),
    ("pm_well_nearsep_left", *backbone(1, -1), -1.0, -(1.0 - 2e-11)),
    ("mp_a", *backbone(-1, 1), 0.2, 0.5), ("mp_b", *backbone(-1, 1), -0.6, -0.3),
    ("mp_c", *backbone(-1, 1), 0.0, 0.999), ("mp_turn", *backbone(-1, 1), 0.5, 0.0),
    ("mp_nearsep", *backbone(-1, 1), 0.3, 0.91),  # v0 replaced below: D ~ 1e-16
    ("phys_pm_well", 0.3, -2.1, 1.0, 0.5), ("phys_pm_left", 0.3, -2.1, -2.0, 0.0),
    ("phys_pm_cross", 0.3, -2.1, 0.1, 3.0),
    ("phys_mp_a", -0.3, 2.1, 0.5, 1.0), ("phys_mp_b", -0.3, 2.1, -1.2, -0.4),
    ("phys_pp", 0.7, 1.3, 0.4, -2.0), ("phys_harm", 0.0, 1.7, 0.3, -0.8),
    # exactly on a separatrix
    ("sep_pm_right", *backbone(1, -1), 1.0, 1.0), ("sep_pm_left", *backbone(1, -1), -1.0, -1.0),
    ("sep_mp_centre", *backbone(-1, 1), 0.0, 1.0), ("sep_mp_half", *backbone(-1, 1), 0.5, 0.75),
    ("sep_mp_neg", *backbone(-1, 1), -0.5, -0.75),
]


def below(w):
    """The largest double strictly below the exact rational w."""
    d = float(w)
    return d if Fraction(d) < w else math.nextafter(d, -math.inf)


def class2_nearsep_state(target):
    """A backbone (-1,+1) state (x0, v0) with 0 < D = (1 - x0^2)^2 - v0^2 < target,
    found by walking x0 upwards from 0.3 in steps of 2^-40 (deterministic)."""
    for i in range(1, 2_000_000):
        x0 = 0.3 + i * 2.0 ** -40
        w = 1 - Fraction(x0) ** 2
        v0 = below(w)
        D = w * w - Fraction(v0) ** 2
        if 0 < D < target:
            return x0, v0
    raise RuntimeError("no state found")


def states():
    out = []
    for label, c4, c2, x0, v0 in STATES:
        if label == "mp_nearsep":
            w = 1 - Fraction(x0) ** 2
            v0 = below(w)
        if label == "pm_cross_nearsep2":
            v0 = -float(mp.sqrt(2 * (mp.mpf(4e-11) - state_energy(c4, c2, x0, 0.0))))
        out.append((label, c4, c2, x0, v0))
    x0, v0 = class2_nearsep_state(Fraction(1, 10 ** 21))
    out.append(("mp_nearsep_extreme", -0.5, 1.0, x0, v0))
    return out


def spectral_table():
    rows = []
    for label, c4, c2, E in CANONICAL:
        o = Orbit(c4, c2, E)
        o.check_hyperbolic_form()
        coeffs = o.coefficients()
        ns = [n for n, _ in coeffs] + [0] * (10 - len(coeffs))
        cs = [c for _, c in coeffs] + [mp.mpf(0)] * (10 - len(coeffs))
        kappa = o.kappa if o.kind != "harmonic" else mp.inf
        rows.append([label, c4, c2, E, o.regime(), o.A1, getattr(o, "A2", mp.mpf(0)),
                     o.one_minus_k(), o.T, o.Omega0, kappa, o.dc(), ns[0]] + cs)
    header = ["label", "c4", "c2", "E", "regime", "A1", "A2", "one_minus_k", "T", "Omega0",
              "kappa", "dc", "n1"] + [f"coef{i}" for i in range(1, 11)]
    write("spectral.csv", header, rows)


def sample_times(T):
    return [float(f * T) for f in FRACTIONS]


def canonical_motion_table():
    rows = []
    for label, c4, c2, E in CANONICAL:
        o = Orbit(c4, c2, E)
        for t in sample_times(o.T):
            x, v = o.canonical(t)
            rows.append((label, c4, c2, E, t, x, v, mp.sqrt(o.A1), max_speed(c4, c2, E)))
    write("motion_canonical.csv",
          ["label", "c4", "c2", "E", "t", "x", "v", "amplitude", "vmax"], rows)


def state_motion_table():
    rows = []
    for label, c4, c2, x0, v0 in states():
        m = StateMotion(c4, c2, x0, v0)
        if m.separatrix:
            times = [0.0, 0.3, -0.3, 1.7, -2.9, 6.0, -7.5]
            amplitude = m.a
        else:
            times = sample_times(m.orbit.T)
            amplitude = mp.sqrt(m.orbit.A1)
        E = state_energy(c4, c2, x0, v0)
        for t in times:
            x, v = m(t)
            rows.append((label, c4, c2, x0, v0, E, t, x, v, amplitude, max_speed(c4, c2, E)))
    write("motion_state.csv",
          ["label", "c4", "c2", "x0", "v0", "E", "t", "x", "v", "amplitude", "vmax"], rows)


def separatrix_table():
    """The closed forms at the exact separatrix of each quartic (D = 0 or E = 0)."""
    rows = []
    for label, c4, c2 in [("pm", 0.5, -1.0), ("mp", -0.5, 1.0), ("phys_pm", 0.3, -2.1),
                          ("phys_mp", -0.3, 2.1)]:
        c4m, c2m = mp.mpf(c4), mp.mpf(c2)
        if c4 > 0:
            a, w = mp.sqrt(-c2m / c4m), mp.sqrt(2 * abs(c2m))
        else:
            a, w = mp.sqrt(c2m / (2 * abs(c4m))), mp.sqrt(c2m)
        for y in (0.0, 1e-6, 0.05, 0.5, 1.0, 2.5, 4.0, 7.0, 10.0, -0.7, -3.0, -10.0, 25.0):
            t = float(mp.mpf(y) / w)
            tm = mp.mpf(t)
            if c4 > 0:
                x, v = a / mp.cosh(w * tm), -a * w * mp.tanh(w * tm) / mp.cosh(w * tm)
            else:
                x, v = a * mp.tanh(w * tm), a * w / mp.cosh(w * tm) ** 2
            rows.append((label, c4, c2, t, x, v, a))
    write("separatrix.csv", ["label", "c4", "c2", "t", "x", "v", "amplitude"], rows)


def energies_table():
    """Well bottoms and barrier tops, correctly rounded from the exact rationals."""
    rows = []
    for c4, c2 in [(0.5, -1.0), (-0.5, 1.0), (0.3, -2.1), (-0.3, 2.1), (0.7, -1.3),
                   (-1.7, 0.9), (1e-3, -3.3)]:
        q = Fraction(c2) ** 2 / (4 * abs(Fraction(c4)))
        minimum = float(-q) if c4 > 0 else -math.inf
        barrier = float(q) if c4 < 0 else 0.0
        rows.append((c4, c2, minimum, barrier))
    write("energies.csv", ["c4", "c2", "potential_minimum", "separatrix_energy"], rows)


def main():
    elliptic_table()
    ellipf_table()
    ellipf_at_table()
    spectral_table()
    canonical_motion_table()
    state_motion_table()
    separatrix_table()
    energies_table()
    check_against_odefun(0.5, -1.0, 1.2, 0.3, 3.0)
    check_against_odefun(-0.3, 2.1, 0.5, 1.0, 2.0)
    print("odefun cross-checks passed")


if __name__ == "__main__":
    main()
