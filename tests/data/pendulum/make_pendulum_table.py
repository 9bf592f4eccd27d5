#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""The plane pendulum theta'' + omega0^2 sin(theta) = 0 (test_pendulum.cpp).

For each case (omega0, E) with E = omega0^2 (2 e) a double, e = E/(2 omega0^2) the
energy in units of the separatrix's, the canonical motion theta(0) = 0, theta'(0) >= 0
is evaluated with mpmath's Jacobi functions (ellipfun, from theta functions; DLMF 22.2)
at 50 digits:
  libration (e < 1), k^2 = e:      sin(theta/2) = k sn(omega0 t | k^2),
                                   theta' = 2 k omega0 cn(omega0 t | k^2)
  rotation (e > 1), k^2 = 1/e:     theta = 2 am(omega0 t/k | k^2),
                                   theta' = 2 (omega0/k) dn(omega0 t/k | k^2)
  separatrix (e = 1):              theta = 4 atan(exp(omega0 t)) - pi, theta' = 2 omega0 sech(omega0 t)
with am(u) = j pi + atan2(sn r, cn r), u = 2 j K + r (DLMF 22.16.1). T = 4K/omega0
(libration), the clock 4 K k/omega0 (rotation: theta' repeats after half of it).
Rows "state" start instead from the double state (theta0, dtheta0) written, placed on
the canonical motion by u0 = F(phi0 | k^2) (mpmath ellipf; libration: sn u0 =
sin(theta0/2)/k, cn u0 = dtheta0/(2 k omega0); rotation: am(u0) = theta0/2 with
theta0 in [-pi, pi] and dtheta0 > 0). Each time is the double t = fraction * T (or a
multiple of 1/omega0 at the separatrix) written with 17 digits; values carry 25.

Run: /usr/bin/python3 make_pendulum_table.py > pendulum.csv
"""
import mpmath as mp

mp.mp.dps = 50

# (omega0, e = E/(2 omega0^2) targets); the double E = 2 omega0^2 e is the input.
LIBRATION_K = [0.05, 0.5, 0.9, 1 - 1e-6, 1 - 1e-9, 1 - 1e-12]
ROTATION_K = [0.05, 0.5, 0.9, 1 - 1e-6, 1 - 1e-9, 1 - 1e-12]
OMEGAS = [1.0, 2.5]
FRACTIONS = ["0", "0.1", "0.23", "0.25", "0.49", "0.5", "0.77", "1", "2.3"]
SEP_TIMES = ["-3", "-0.5", "0", "0.7", "2", "8"]
# (omega0, theta0, dtheta0)
STATES = [(1.0, 0.3, 0.4), (1.0, -2.0, -0.9), (2.5, 2.9, 0.2), (1.0, 1.0, 2.5), (2.5, -3.0, 4.9),
          (1.0, 0.5, 1.9999)]


def fmt(x):
    return mp.nstr(x, 25, min_fixed=-5, max_fixed=5) if x != 0 else "0"


def jac(u, m):
    return mp.ellipfun("sn", u, m=m), mp.ellipfun("cn", u, m=m), mp.ellipfun("dn", u, m=m)


def motion(w, E, u0=mp.mpf(0)):
    """(regime, T, clock, theta(t), theta'(t)) of energy E from the phase u0."""
    e = E / (2 * w * w)
    if e < 1:
        m = e
        k = mp.sqrt(m)
        K = mp.ellipk(m)

        def th(t):
            sn, cn, dn = jac(w * t + u0, m)
            return 2 * mp.atan2(k * sn, dn)

        def dth(t):
            return 2 * k * w * jac(w * t + u0, m)[1]

        return "libration", 4 * K / w, th, dth
    if e > 1:
        m = 1 / e
        k = mp.sqrt(m)
        K = mp.ellipk(m)

        def th(t):
            u = w * t / k + u0
            j = mp.nint(u / (2 * K))
            sn, cn, dn = jac(u - 2 * j * K, m)
            return 2 * (j * mp.pi + mp.atan2(sn, cn))

        def dth(t):
            return 2 * w / k * jac(w * t / k + u0, m)[2]

        return "rotation", 4 * K * k / w, th, dth
    return ("separatrix", mp.inf, lambda t: 4 * mp.atan(mp.exp(w * t)) - mp.pi,
            lambda t: 2 * w / mp.cosh(w * t))


def rows():
    out = []
    for w in OMEGAS:
        energies = [2 * w * w * k * k for k in LIBRATION_K] + [2 * w * w / (k * k) for k in ROTATION_K]
        energies.append(2 * w * w)
        for E in energies:
            Em = mp.mpf(E)
            regime, T, th, dth = motion(mp.mpf(w), Em)
            times = ([float(mp.mpf(f) * T) for f in FRACTIONS] if T != mp.inf else
                     [float(mp.mpf(s) / w) for s in SEP_TIMES])
            for t in times:
                out.append(("energy", w, E, "", "", regime, T, t, th(t), dth(t)))
    for w, a, v in STATES:
        wm, am, vm = mp.mpf(w), mp.mpf(a), mp.mpf(v)
        E = vm * vm / 2 + 2 * wm * wm * mp.sin(am / 2) ** 2
        e = E / (2 * wm * wm)
        if e < 1:
            k = mp.sqrt(e)
            phi = mp.atan2(mp.sin(am / 2) / k, vm / (2 * k * wm))
            u0 = mp.ellipf(phi, e)
        else:
            u0 = mp.ellipf(am / 2, 1 / e)
        regime, T, th, dth = motion(wm, E, u0)
        base = th(0)
        for f in FRACTIONS:
            t = float(mp.mpf(f) * T)
            out.append(("state", w, float(E), a, v, regime, T, t, th(t) - base + am, dth(t)))
    return out


def main():
    print("# The plane pendulum from mpmath's Jacobi functions (make_pendulum_table.py)")
    print("start,omega0,energy,theta0,dtheta0,regime,T,t,theta,dtheta")
    for start, w, E, a, v, regime, T, t, th, dth in rows():
        Ts = "inf" if T == mp.inf else fmt(T)
        print(",".join([start, repr(w), repr(E), repr(a) if a != "" else "", repr(v) if v != "" else "",
                        regime, Ts, repr(t), fmt(th), fmt(dth)]))


main()
