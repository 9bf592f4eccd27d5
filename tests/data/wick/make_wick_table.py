#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Imaginary-time images of the bound motions of the quartic backbone (test_wick.cpp).

For every bound regime of V(q) = sigma q^4/2 + gamma q^2 (eq:quartic_backbone) at three
energies each, the canonical real-time motion q(t) (Appendix B; DLMF 22.13, 22.17)
  class 1, k < 1:  q = sqrt(A1) cn(Omega_L t | k^2)
  class 1, k > 1:  q = sqrt(A1) dn(k Omega_L t | 1/k^2)
  class 2:         q = sqrt(A1) sn(Omega_L t | k^2)
  harmonic (0,+1): q = sqrt(eps) cos(sqrt(2) t)  and its odd partner sqrt(eps) sin(sqrt(2) t)
is evaluated at the imaginary time t = i tau with mpmath's ellipfun (theta functions) at
the complex argument i Omega_L tau: the even branch Q(tau) = q(i tau), the odd branch
P(tau) = -i q(i tau); the script checks that the other part vanishes. This is the route
the C++ closed forms (real Jacobi functions of the complementary modulus, DLMF
22.6.12-14) do not take. Each case is cross-checked against mpmath.odefun (Taylor
integration) of the image equation, (-sigma, -gamma) at -eps for the even branch and
(sigma, -gamma) at +eps for the odd one, at half the blow-up time.

The blow-up time tau* = K'(k)/Omega_L (k > 1: K(sqrt(1 - 1/k^2))/(k Omega_L)); Omega0 =
2 pi/T with T = 4 Re K(k)/Omega_L; decay = Omega0 tau*, the exponent per harmonic.
Every input (eps, and each tau = fraction * tau* rounded to a double) is the exact double
written, with 17 significant digits; the values carry 25. Column conditioning is
|d ln Q/d ln tau| = |tau Q'(tau)/Q(tau)| (mp.diff), the factor by which one rounding of
tau, or of the scale of the closed form's argument, is amplified in Q.

Run: /usr/bin/python3 make_wick_table.py > wick_images.csv
"""
import mpmath as mp

mp.mp.dps = 50

# (regime name, sigma, gamma, energies)
CASES = [
    ("single_well", 1, 1, [1e-6, 0.5, 20.0]),
    # Toward the harmonic limits (k -> 0, or k -> inf in a well): the image's modulus
    # tends to 1 and its pole recedes like ln(4/k).
    ("single_well", 1, 1, [1e-10, 1e-14]),
    ("barrier_well", -1, 1, [1e-10]),
    ("double_well_inside", 1, -1, [-0.4999999999]),
    ("pure_quartic", 1, 0, [1e-6, 1.0, 100.0]),
    ("double_well_over", 1, -1, [1e-6, 0.3, 5.0]),
    ("double_well_inside", 1, -1, [-1e-6, -0.2, -0.45]),
    ("barrier_well", -1, 1, [0.499999, 0.2, 1e-3]),
    ("harmonic", 0, 1, [1e-6, 1.0, 100.0]),
]
FRACTIONS = ["0.1", "0.3", "0.5", "0.7", "0.9", "0.99", "0.999"]
HARMONIC_TAUS = [0.25, 1.0, 4.0, 12.0]


def real_motion(sigma, gamma, eps):
    """(q(t) for complex t, tau*, Omega0, parity) of the canonical motion."""
    c4, c2, E = mp.mpf(sigma) / 2, mp.mpf(gamma), mp.mpf(eps)
    if sigma == 0:
        w = mp.sqrt(2 * c2)
        a = mp.sqrt(E / c2)
        return (lambda t: a * mp.cos(w * t)), mp.inf, w, "even", (lambda t: a * mp.sin(w * t))
    s = mp.sqrt(c2 * c2 + 4 * c4 * E)
    A1, A2 = (-c2 + s) / (2 * c4), (-c2 - s) / (2 * c4)
    if sigma > 0:
        A1, A2 = max(A1, A2), min(A1, A2)
    else:
        A1, A2 = min(A1, A2), max(A1, A2)
    zeta = mp.sqrt(2 * abs(c4))
    a = mp.sqrt(A1)
    if sigma > 0:
        OmL = zeta * mp.sqrt(A1 - A2)
        k2 = A1 / (A1 - A2)
        if k2 < 1:
            q = lambda t: a * mp.ellipfun("cn", OmL * t, m=k2)
            ReK, Kp = mp.ellipk(k2), mp.ellipk(1 - k2)
        else:
            k = mp.sqrt(k2)
            q = lambda t: a * mp.ellipfun("dn", k * OmL * t, m=1 / k2)
            ReK, Kp = mp.ellipk(1 / k2) / k, mp.ellipk(1 - 1 / k2) / k
        parity = "even"
    else:
        OmL = zeta * mp.sqrt(A2)
        k2 = A1 / A2
        q = lambda t: a * mp.ellipfun("sn", OmL * t, m=k2)
        ReK, Kp = mp.ellipk(k2), mp.ellipk(1 - k2)
        parity = "odd"
    T = 4 * ReK / OmL
    return q, Kp / OmL, 2 * mp.pi / T, parity, None


def image(q, parity, tau):
    z = q(mp.mpc(0, tau))
    if parity == "even":
        value, other = z.real, z.imag
    else:
        value, other = z.imag, z.real  # -i q(i tau) = Im q + ... : -i (x + i y) = y - i x
    assert abs(other) <= mp.mpf(10) ** -40 * (1 + abs(value)), (tau, z)
    return value


def image_equation(sigma, gamma, eps, parity):
    """(c4, c2, E) of the image's own equation (dQ/dtau)^2 = 2E - 2(c4 Q^4 + c2 Q^2)."""
    c4, c2, E = mp.mpf(sigma) / 2, mp.mpf(gamma), mp.mpf(eps)
    return (-c4, -c2, -E) if parity == "even" else (c4, -c2, E)


def cross_check(sigma, gamma, eps, parity, f, start, tau):
    c4, c2, E = image_equation(sigma, gamma, eps, parity)
    q0 = start
    v0 = mp.mpf(0) if parity == "even" else mp.sqrt(2 * E)
    if parity == "odd":
        q0 = mp.mpf(0)
    sol = mp.odefun(lambda t, y: [y[1], -(4 * c4 * y[0] ** 3 + 2 * c2 * y[0])], 0, [q0, v0])
    got = sol(tau)[0]
    want = f(tau)
    assert abs(got - want) <= mp.mpf(10) ** -25 * abs(want), (sigma, gamma, eps, tau, got, want)


def g17(x):
    return repr(float(x))


def main():
    print("# Imaginary-time images q(i tau) of the canonical motions (make_wick_table.py)")
    print("regime,sigma,gamma,epsilon,branch,tau_star,Omega0,decay,fraction,tau,image,"
          "conditioning")
    for name, sigma, gamma, energies in CASES:
        for eps in energies:
            q, ts, w0, parity, q_odd = real_motion(sigma, gamma, eps)
            branches = [(parity, q)] if q_odd is None else [("even", q), ("odd", q_odd)]
            for par, qq in branches:
                branch = "bounce" if par == "even" else "transit"
                f = lambda tau, qq=qq, par=par: image(qq, par, tau)
                if ts == mp.inf:
                    points = [("-", t) for t in HARMONIC_TAUS]
                    ts_text, decay_text = "inf", "inf"
                else:
                    points = [(fr, float(mp.mpf(fr) * ts)) for fr in FRACTIONS]
                    ts_text, decay_text = mp.nstr(ts, 25), mp.nstr(w0 * ts, 25)
                start = f(0)
                check_tau = HARMONIC_TAUS[1] if ts == mp.inf else float(ts / 2)
                cross_check(sigma, gamma, eps, par, f, start, mp.mpf(check_tau))
                for fr, tau in points:
                    value = f(mp.mpf(tau))
                    # d ln|Q|/d ln tau: how many ulps one rounding of tau (or of the scale
                    # of the argument) costs.
                    cond = abs(tau * mp.diff(f, mp.mpf(tau)) / value)
                    print(",".join([name, str(sigma), str(gamma), g17(eps), branch, ts_text,
                                    mp.nstr(w0, 25), decay_text, fr, g17(tau),
                                    mp.nstr(value, 25), mp.nstr(cond, 6)]))


if __name__ == "__main__":
    main()
