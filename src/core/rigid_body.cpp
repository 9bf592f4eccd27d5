// SPDX-License-Identifier: BSD-3-Clause
#include "core/rigid_body.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/detail/body_checks.hpp"
#include "core/detail/exact.hpp"
#include "core/detail/messages.hpp"
#include "core/detail/spectral_build.hpp"
#include "core/elliptic.hpp"
#include "core/detail/rk4_grid.hpp"

namespace quartic::core {

std::string_view to_string(Branch b) {
    switch (b) {
    case Branch::c1_greater: return "C1>C3";
    case Branch::c3_greater: return "C3>C1";
    case Branch::separatrix: return "separatrix";
    case Branch::constant: return "constant";
    }
    return "separatrix";
}

namespace {

constexpr const char* body_fn = "quartic::core::TorqueFreeBody";
constexpr double inf = std::numeric_limits<double>::infinity();

// A body in units where its largest moment and its largest |ω| lie in [1, 2): both
// divided by powers of two, so nothing is rounded. Euler's equations do not change when
// all moments are scaled, and ω(t) = rate ω̂(rate t).
struct Normalized {
    Vec3 I{}, w{};
    double rate = 1;
};
Normalized normalized(const Vec3& I, const Vec3& w) {
    const auto power_of_two = [](const Vec3& v) {
        return std::ldexp(1.0,
                          std::ilogb(std::max({std::abs(v[0]), std::abs(v[1]), std::abs(v[2])})));
    };
    const double m = power_of_two(I);
    Normalized n;
    n.rate = power_of_two(w);
    for (int i = 0; i < 3; ++i) {
        n.I[i] = I[i] / m;
        n.w[i] = w[i] / n.rate;
    }
    return n;
}

// The kinetic energy ½ Σ I ω² and L² = Σ I² ω².
std::array<double, 2> energy_and_momentum(const Vec3& I, const Vec3& w) {
    double E = 0, L2 = 0;
    for (int i = 0; i < 3; ++i) {
        E += I[i] * w[i] * w[i] / 2;
        L2 += I[i] * I[i] * w[i] * w[i];
    }
    return {E, L2};
}

// user[p]: the user axis of principal axis p (0 major, 1 intermediate, 2 minor).
std::array<int, 3> principal_axes(const Vec3& I) {
    std::array<int, 3> user{0, 1, 2};
    std::stable_sort(user.begin(), user.end(), [&](int a, int b) { return I[a] > I[b]; });
    return user;
}

// C1 - C3 = a²ω1² - c²ω3² = (I1 - I3)/(I1 I2 I3) · [I1 (I1 - I2) ω1² - I3 (I2 - I3) ω3²]
// (the scalings of eq:asym_euler), the bracket a polynomial in the doubles evaluated
// exactly (detail/exact.hpp) and rounded once: the difference keeps its relative
// accuracy, and its exact sign, however close to the separatrix. (From the rounded
// scaled rates it would carry an error ~1e-16 C/|C1 - C3|, which feeds T.)
double exact_C1_minus_C3(const Vec3& I, const Vec3& w) {
    const detail::Expansion w1 = detail::exact_square(w[0]), w3 = detail::exact_square(w[2]);
    detail::Expansion bracket = w1 * I[0] * I[0];
    bracket.add(w1 * I[0] * -I[1]);
    bracket.add(w3 * I[2] * I[2]);
    bracket.add(w3 * I[1] * -I[2]);
    return bracket.value() * ((I[0] - I[2]) / (I[0] * I[1] * I[2]));
}

// The scaled rates of eq:asym_euler for sorted moments I1 > I2 > I3 and the
// constants C1 = y1² + y2², C3 = y2² + y3² (Method, sec:method_spacecraft), with
// C1 - C3 exact to rounding.
struct ScaledRates {
    Vec3 scale{}, y{};
    double C1 = 0, C3 = 0, C1_minus_C3 = 0;
};
ScaledRates scaled_rates(const Vec3& I, const Vec3& w) {
    ScaledRates s;
    s.scale = {std::sqrt((I[0] - I[2]) * (I[0] - I[1]) / (I[1] * I[2])),
               -std::sqrt((I[1] - I[2]) * (I[0] - I[1]) / (I[0] * I[2])),
               std::sqrt((I[1] - I[2]) * (I[0] - I[2]) / (I[0] * I[1]))};
    for (int p = 0; p < 3; ++p) s.y[p] = s.scale[p] * w[p];
    const auto [y1, y2, y3] = s.y;
    s.C1 = std::fma(y1, y1, y2 * y2);
    s.C3 = std::fma(y3, y3, y2 * y2);
    // |C1 - C3| <= Cmax, which the separately rounded C may break by an ulp near a
    // steady spin (Cmin ~ 0).
    const double d = exact_C1_minus_C3(I, w);
    s.C1_minus_C3 = std::copysign(std::min(std::abs(d), std::max(s.C1, s.C3)), d);
    return s;
}

// eq:Dzhanibekov_period, T = 4 K(sqrt(Cmin/Cmax))/sqrt(Cmax), with k'² = |C1 - C3|/Cmax
// taken from the difference itself; +inf at the separatrix C1 = C3.
double dzhanibekov_period(double C1, double C3, double C1_minus_C3) {
    if (C1_minus_C3 == 0) return inf;
    const double cmax = std::max(C1, C3), cmin = std::min(C1, C3);
    return 4 * complete_K(cmin / cmax, std::abs(C1_minus_C3) / cmax) / std::sqrt(cmax);
}

// The three physical quartics of the Method (eq:proof_space_class): c4 = ±1/2 and
// the energy ℰ of each scaled rate, with C3 - C1 taken from the difference.
struct AxisQuartic {
    Quartic u;
    double energy = 0;
};
std::array<AxisQuartic, 3> axis_quartics(const ScaledRates& s) {
    const double d = s.C1_minus_C3;
    return {AxisQuartic{{0.5, (-d - s.C1) / 2}, s.C1 * -d / 2},
            AxisQuartic{{-0.5, (s.C1 + s.C3) / 2}, s.C1 * s.C3 / 2},
            AxisQuartic{{0.5, (d - s.C3) / 2}, s.C3 * d / 2}};
}

// dy/dt of eq:asym_euler: (-y2 y3, +y3 y1, -y1 y2).
Vec3 scaled_rate_derivative(const Vec3& y) { return {-y[1] * y[2], y[2] * y[0], -y[0] * y[1]}; }

// dc and harmonics of ω = (sign/scale) · canonical series, in units of ω.
void fill_spectrum(BodyAxis& a, const Motion& m, double omega_per_y) {
    a.params = m.params();
    a.odd_parity = m.regime() != Regime::even_dc;
    a.harmonics.clear();
    a.dc = 0;
    if (m.regime() == Regime::equilibrium) {
        a.dc = m.position(0) * omega_per_y;
        return;
    }
    if (!m.series()) return;  // separatrix: a continuum, no lines
    const double f = m.sign() * omega_per_y;
    a.dc = m.series()->dc() * f;
    for (Harmonic h : m.series()->terms()) {
        h.coefficient *= f;
        a.harmonics.push_back(h);
    }
}

// The same from parameters alone (the intermediate axis, the separatrix): the
// canonical series of p, resting value `rest` for an equilibrium.
void fill_spectrum(BodyAxis& a, const SpectralParams& p, double omega_per_y, double rest,
                   double tol) {
    a.params = p;
    a.odd_parity = p.kind.regime != Regime::even_dc;
    a.dc = p.kind.regime == Regime::equilibrium ? rest * omega_per_y
           : p.kind.regime == Regime::even_dc   ? p.dc * omega_per_y
                                                : 0.0;
    a.harmonics = harmonics(p, tol);
    for (Harmonic& h : a.harmonics) h.coefficient *= omega_per_y;
}

// The intermediate axis (class 2) from the amplitudes of eq:proof_space_class,
// A1 = Cmin, A2 = Cmax, i.e. with its discriminant D = c2² - 2ℰ = ((C1 - C3)/2)² taken
// from C1 - C3. Near the separatrix that D is a difference of nearly equal numbers that
// the rounded c2 and ℰ cannot carry: a state-based Motion loses its digits there
// (measured: T wrong by 1e-5 relative at C1/C3 = 1 + 2e-6).
SpectralParams intermediate_axis_params(const AxisQuartic& q, const ScaledRates& s, double y2) {
    const double half_gap = std::abs(s.C1_minus_C3) / 2;
    Classification kind{{-1, 1}, 2, Regime::odd};
    if (s.C1_minus_C3 == 0) kind.regime = Regime::separatrix;
    if (std::min(s.C1, s.C3) == 0 || (kind.regime == Regime::separatrix && s.y[0] == 0)) {
        kind.regime = Regime::equilibrium;
        return detail::equilibrium_params(q.u, q.energy, half_gap * half_gap, kind, y2);
    }
    // √D itself: D underflows within 1e-154 of the separatrix, √D = |C1 - C3|/2 does not.
    return detail::spectral_params_from_root(q.u, q.energy, half_gap, kind);
}

// The fastest local frequency of the motion: the largest sqrt|U''| of the three axis
// quartics on their orbits, sqrt(4 Cmax + Cmin) (U'' = 6y1² + C3 - 2C1 with y1² <= C1,
// and likewise); for a symmetric top (C = 0, Ω²) it is 2|Ω|.
double fastest_frequency(double C1, double C3) {
    return std::sqrt(4 * std::max(C1, C3) + std::min(C1, C3));
}

// eq:C1C3 from E and L² for sorted moments (exact for equal moments, where the scaled
// rates degenerate).
std::array<double, 2> C1_C3_from_invariants(const Vec3& I, double E, double L2) {
    const double J = I[0] * I[1] * I[2];
    return {std::max(0.0, (I[0] - I[1]) / J * (L2 - 2 * E * I[2])),
            std::max(0.0, (I[1] - I[2]) / J * (2 * E * I[0] - L2))};
}

Vec3 sorted(const Vec3& v, const std::array<int, 3>& user) {
    return {v[user[0]], v[user[1]], v[user[2]]};
}

// +1 when sorting the moments is a cyclic relabelling of the user's axes, -1 when it is
// odd (a reflection). ω is a pseudovector: in a reflected frame Euler's equations read
// I ω' = -(Iω) × ω, so the principal-frame motion is that of -ω (eq:asym_euler holds
// for ω_principal = parity · ω_user).
double handedness(const std::array<int, 3>& user) {
    const int inversions = (user[0] > user[1]) + (user[0] > user[2]) + (user[1] > user[2]);
    return inversions % 2 == 0 ? 1.0 : -1.0;
}

// ω in the principal frame (major, intermediate, minor), right-handed.
Vec3 principal_omega(const Vec3& w, const std::array<int, 3>& user) {
    const double h = handedness(user);
    return {h * w[user[0]], h * w[user[1]], h * w[user[2]]};
}

// C1 - C3 at the distance δ = 2 I2 E/L² - 1 from the separatrix: eq:C1C3 gives
// C1 - C3 = (I1 - I3)(L² - 2 I2 E)/(I1 I2 I3) = -δ L² (I1 - I3)/(I1 I2 I3) (sorted
// moments), bounded by Cmax as in scaled_rates.
double gap_at_distance(const Vec3& I, const Vec3& w, double delta, const ScaledRates& s) {
    const double L2 = energy_and_momentum(I, w)[1];
    const double d = -delta * L2 * ((I[0] - I[2]) / (I[0] * I[1] * I[2]));
    return std::copysign(std::min(std::abs(d), std::max(s.C1, s.C3)), d);
}

// The branch of the motion: which of C1, C3 is larger (eq:C1C3), or the separatrix.
Branch branch_of(double C1_minus_C3) {
    return C1_minus_C3 > 0   ? Branch::c1_greater
           : C1_minus_C3 < 0 ? Branch::c3_greater
                             : Branch::separatrix;
}

// Steady spin about the major or minor axis: every scaled rate is at rest, the spinning
// one at the bottom of its (+1,-1) well (D = 0 there). The spectra of those two axes.
void fill_steady_spin(std::array<BodyAxis, 3>& axes, const std::array<int, 3>& user,
                      const std::array<AxisQuartic, 3>& q, const ScaledRates& s, double handedness,
                      double tol) {
    for (int p : {0, 2}) {
        const Classification kind{archetype_of(q[p].u), 1, Regime::equilibrium};
        const SpectralParams params =
            s.y[p] == 0 ? Motion::from_state(q[p].u, 0, 0, tol).params()
                        : detail::equilibrium_params(q[p].u, q[p].energy, 0.0, kind, s.y[p]);
        fill_spectrum(axes[user[p]], params, handedness / s.scale[p], s.y[p], tol);
    }
}

}  // namespace

TorqueFreeBody::TorqueFreeBody(const Vec3& inertia, const Vec3& omega0, double tol)
    : TorqueFreeBody(inertia, omega0, tol, std::numeric_limits<double>::quiet_NaN()) {}

TorqueFreeBody TorqueFreeBody::at_distance(const Vec3& inertia, const Vec3& omega0, double delta,
                                           double tol) {
    return TorqueFreeBody(inertia, omega0, tol, delta);
}

TorqueFreeBody::TorqueFreeBody(const Vec3& inertia, const Vec3& omega0, double tol, double delta) {
    detail::check_body(body_fn, inertia, omega0);
    const auto [E, L2] = energy_and_momentum(inertia, omega0);
    E_ = E;
    L2_ = L2;
    // Solved in normalized units (products of moments and squares of rates stay clear
    // of underflow and overflow), then scaled back by rescale_outputs.
    const Normalized n = normalized(inertia, omega0);
    inertia_ = n.I;
    omega0_ = n.w;
    rate_ = n.rate;
    const std::array<int, 3> user = principal_axes(inertia_);
    for (int p = 0; p < 3; ++p) order_[user[p]] = p;
    for (int i = 0; i < 3; ++i) {
        axes_[i].axis = i + 1;
        axes_[i].principal = order_[i] + 1;
    }
    const Vec3 I = sorted(inertia_, user);
    if (I[0] == I[1] || I[1] == I[2])
        solve_symmetric(tol);
    else
        solve_asymmetric(tol, delta);
    rescale_outputs();
}

// The reported values in the user's units: rates scale like r, times like 1/r, the
// constants C and the squared amplitudes like r², the quartic energies like r⁴.
void TorqueFreeBody::rescale_outputs() {
    const double r = rate_, r2 = r * r;
    C1_ *= r2;
    C3_ *= r2;
    T_ /= r;
    Omega0_ *= r;
    for (BodyAxis& a : axes_) {
        a.quartic.c2 *= r2;
        a.energy *= r2 * r2;
        a.dc *= r;
        for (Harmonic& h : a.harmonics) h.coefficient *= r;
        SpectralParams& p = a.params;
        p.quartic = a.quartic;
        p.energy *= r2 * r2;
        p.A1 *= r2;
        p.A2 *= r2;
        p.Omega_L *= r;
        p.T /= r;
        p.Omega0 *= r;
        p.dc *= r;
    }
}

void TorqueFreeBody::solve_asymmetric(double tol, double delta) {
    const std::array<int, 3> user = principal_axes(inertia_);
    handedness_ = handedness(user);
    const Vec3 I = sorted(inertia_, user), w = principal_omega(omega0_, user);
    ScaledRates s = scaled_rates(I, w);
    if (!std::isnan(delta)) s.C1_minus_C3 = gap_at_distance(I, w, delta, s);
    y0_ = s.y;
    C1_ = s.C1;
    C3_ = s.C3;
    C1_minus_C3_ = s.C1_minus_C3;
    branch_ = branch_of(s.C1_minus_C3);
    T_ = dzhanibekov_period(s.C1, s.C3, s.C1_minus_C3);
    Omega0_ = std::isfinite(T_) ? 2 * std::numbers::pi / T_ : 0.0;

    const std::array<AxisQuartic, 3> q = axis_quartics(s);
    for (int p = 0; p < 3; ++p) {
        BodyAxis& a = axes_[user[p]];
        a.scale = s.scale[p];
        a.quartic = q[p].u;
        a.energy = q[p].energy;
    }
    BodyAxis& middle = axes_[user[1]];
    fill_spectrum(middle, intermediate_axis_params(q[1], s, s.y[1]), handedness_ / s.scale[1],
                  s.y[1], tol);
    if (branch_ == Branch::separatrix) return solve_separatrix(tol);
    if (s.y[1] == 0 && (s.y[0] == 0 || s.y[2] == 0))
        return fill_steady_spin(axes_, user, q, s, handedness_, tol);

    // The stable axis of the odd branch (3 when C1 > C3, 1 when C3 > C1) is the one
    // motion solved from its state (Appendix B: a time shift and a sign). The other
    // two follow from the invariants and eq:asym_euler (see scaled_omega), which also
    // keeps from_state away from the even_dc axis: near a steady spin that axis sits
    // at the bottom of its well, where a state-based placement loses its modulus.
    const int odd = branch_ == Branch::c1_greater ? 2 : 0, even = 2 - odd;
    const Vec3 dy = scaled_rate_derivative(s.y);
    // The state places the phase: y_o(t) = sign · canonical(t + shift). The canonical
    // motion itself is built from the exact ℰ (Motion::canonical): near the separatrix
    // ℰ = C3 (C1 - C3)/2 is far smaller than the terms of v²/2 + U(x) at the state, so
    // the energy recomputed from a rounded c2 and state would carry a relative error
    // ~1e-16 |U(x0)|/ℰ into T, and with it an error growing with t.
    const Motion placed = Motion::from_state(q[odd].u, s.y[odd], dy[odd], tol);
    odd_sign_ = placed.sign();
    odd_shift_ = placed.time_shift();
    motions_.assign(1, Motion::canonical(q[odd].u, q[odd].energy, tol));
    refine_shift(q[odd].u, s.y[odd], dy[odd]);
    // Spectra from the exact invariants: ℰ and D = c2² + 2ℰ = (C3/2)² (axis 1) or
    // (C1/2)² (axis 3), eq:proof_space_class.
    const Vec3 D = {s.C3 * s.C3 / 4, 0.0, s.C1 * s.C1 / 4};
    for (int p : {odd, even}) {
        const Classification kind{archetype_of(q[p].u), 1,
                                  p == odd ? Regime::odd : Regime::even_dc};
        const double sign = p == odd ? odd_sign_ : std::copysign(1.0, s.y[p]);
        fill_spectrum(axes_[user[p]], detail::spectral_params(q[p].u, q[p].energy, D[p], kind),
                      sign * handedness_ / s.scale[p], s.y[p], tol);
    }
}

// The state's own shift came with the modulus of its rounded energy. One Gauss-Newton
// step along the accurate orbit, whose tangent in the phase plane is (v, -U'(x)), moves
// sign · canonical(shift) onto the state (x0, v0).
// The step is taken only where it exceeds what the series' own rounding (~64 ε of the
// amplitude A = √A1 in x and of V = (A1 - A2)/2, max |v|, in v) puts into it: on the
// plateau (x0 and v0 both small beside a separatrix, where the state's energy is
// accurate anyway) the residual is that rounding, and divided by the small tangent it
// would move the shift anywhere (by 0.09 at 1 - C1/C3 = 6e-100, by 1e134 at 1e-299).
void TorqueFreeBody::refine_shift(const Quartic& u, double x0, double v0) {
    const Motion& m = motions_[0];
    const double x = odd_sign_ * m.position(odd_shift_);
    const double v = odd_sign_ * m.velocity(odd_shift_);
    const double a = force(u, x);
    const double norm2 = v * v + a * a;
    if (!(norm2 > 0)) return;
    const double step = ((x0 - x) * v + (v0 - v) * a) / norm2;
    const SpectralParams& p = m.params();
    const double noise = 64 * std::numeric_limits<double>::epsilon() *
                         (std::sqrt(p.A1) * std::abs(v) + (p.A1 - p.A2) / 2 * std::abs(a)) / norm2;
    if (std::abs(step) > noise) odd_shift_ += step;
}

// C1 = C3 = C (eq:spectral_sep in the scaled rates): with u = u0 + sqrt(C) t,
// y1 = σ1 sqrt(C) sech u, y2 = σ1 σ3 sqrt(C) tanh u, y3 = σ3 sqrt(C) sech u, which
// solves eq:asym_euler; sinh u0 = σ1 σ3 y2(0)/|y1(0)|. y1 = y3 = 0 is the rest on the
// intermediate axis.
void TorqueFreeBody::solve_separatrix(double tol) {
    const std::array<int, 3> user = principal_axes(inertia_);
    const double C = C1_;
    sep_rate_ = std::sqrt(C);
    const bool resting = y0_[0] == 0;
    if (!resting)
        sep_phase_ = std::asinh(std::copysign(1.0, y0_[0] * y0_[2]) * y0_[1] / std::abs(y0_[0]));
    for (int p : {0, 2}) {
        BodyAxis& a = axes_[user[p]];
        const SpectralParams params = resting ? Motion::from_state(a.quartic, 0, 0, tol).params()
                                              : spectral_params(a.quartic, a.energy);
        fill_spectrum(a, params, handedness_ / a.scale, 0.0, tol);
    }
}

void TorqueFreeBody::solve_symmetric(double tol) {
    const std::array<int, 3> user = principal_axes(inertia_);
    const Vec3 I = sorted(inertia_, user);
    const auto [E, L2] = energy_and_momentum(inertia_, omega0_);  // normalized units
    const auto [C1, C3] = C1_C3_from_invariants(I, E, L2);
    C1_ = C1;
    C3_ = C3;
    // The odd moment (the symmetric axis); -1 when all three are equal.
    symmetric_axis_ = I[0] == I[2] ? -1 : I[0] == I[1] ? user[2] : user[0];
    if (symmetric_axis_ >= 0) {
        const int s = symmetric_axis_, a = (s + 1) % 3;
        precession_ = (inertia_[a] - inertia_[s]) * omega0_[s] / inertia_[a];
    }
    const bool rotating = precession_ != 0;
    branch_ = !rotating ? Branch::constant : C1 > C3 ? Branch::c1_greater : Branch::c3_greater;
    T_ = rotating ? 2 * std::numbers::pi / std::abs(precession_) : inf;
    Omega0_ = rotating ? std::abs(precession_) : 0.0;

    // Each component as a harmonic quartic in units of ω: the pair rotates at the
    // precession rate (x'' = -Ω² x), the symmetric component is constant.
    const Vec3 sorted_scale = {std::sqrt((I[0] - I[2]) * (I[0] - I[1]) / (I[1] * I[2])),
                               -std::sqrt((I[1] - I[2]) * (I[0] - I[1]) / (I[0] * I[2])),
                               std::sqrt((I[1] - I[2]) * (I[0] - I[2]) / (I[0] * I[1]))};
    for (int i = 0; i < 3; ++i) {
        BodyAxis& ax = axes_[i];
        ax.scale = sorted_scale[order_[i]];
        const bool pair = symmetric_axis_ >= 0 && i != symmetric_axis_;
        ax.quartic = {0, pair ? precession_ * precession_ / 2 : 0.0};
        // ω_i' = Ω ω_{i+1} for the first of the pair, -Ω ω_{i-1} for the second.
        double v0 = 0;
        if (pair)
            v0 = (i == (symmetric_axis_ + 1) % 3) ? precession_ * omega0_[(i + 1) % 3]
                                                  : -precession_ * omega0_[(i + 2) % 3];
        const Motion m = Motion::from_state(ax.quartic, omega0_[i], v0, tol);
        ax.energy = energy(ax.quartic, omega0_[i], v0);
        fill_spectrum(ax, m, 1.0);
    }
}

Vec3 TorqueFreeBody::omega(double t) const {
    Vec3 w = scaled_omega(rate_ * t);
    for (double& c : w) c *= rate_;
    return w;
}

double TorqueFreeBody::precession_rate() const { return precession_ * rate_; }

// y2 at the canonical time tau of the odd stable axis, from y_o and y_e there. Where
// y_o² > C_o/2 (C_o = C3 or C1, y_o's squared amplitude A1), eq:asym_euler gives
// y2 = -y_o'/y_e (y3' = -y1 y2, y1' = -y2 y3) with y_e² > C_o/2. On the plateau, where
// y_o and y_e are both small, that ratio carries the series' absolute error of y_o'
// divided by y_e (2.3e-10 relative at 1 - C3/C1 = 2e-12); there y2² = C_o - y_o² =
// (√C_o - |y_o|)(√C_o + |y_o|) instead, with |y_o| <= |y2|, and the sign of -y_o'/y_e
// from the phase: the canonical cosine falls on (0, T/2) mod T, rises on (T/2, T).
double TorqueFreeBody::intermediate_rate(double tau, double y_odd, double y_even) const {
    const Motion& m = motions_[0];
    const double A = m.params().A1;
    if (2 * y_odd * y_odd > A) return -odd_sign_ * m.velocity(tau) / y_even;
    const double a = std::sqrt(A), x = std::abs(y_odd);
    const double T = m.params().T;
    const bool falling = tau - T * std::floor(tau / T) < T / 2;
    return std::copysign(std::sqrt((a - x) * (a + x)), (falling ? odd_sign_ : -odd_sign_) * y_even);
}

Vec3 TorqueFreeBody::scaled_omega(double t) const {
    Vec3 w = omega0_;
    if (symmetric_axis_ >= 0 && precession_ != 0) {
        // Symmetric top: (ω_a, ω_b) rotate rigidly at Ω, a = s + 1, b = s + 2 (cyclic).
        const int s = symmetric_axis_, a = (s + 1) % 3, b = (s + 2) % 3;
        const double c = std::cos(precession_ * t), sn = std::sin(precession_ * t);
        w[a] = omega0_[a] * c + omega0_[b] * sn;
        w[b] = omega0_[b] * c - omega0_[a] * sn;
        return w;
    }
    Vec3 y = y0_;
    if (!motions_.empty()) {
        // With y_o the odd stable axis and y_e the even_dc one (o, e = 3, 1 when C1 > C3,
        // 1, 3 when C3 > C1): y_e² = |C1 - C3| + y_o² (C1 = y1² + y2², C3 = y2² + y3²),
        // y_e keeps its sign; y2 as intermediate_rate gives it.
        const int odd = branch_ == Branch::c1_greater ? 2 : 0, even = 2 - odd;
        y[odd] = odd_sign_ * motions_[0].position(t + odd_shift_);
        y[even] = std::copysign(std::sqrt(std::abs(C1_minus_C3_) + y[odd] * y[odd]), y0_[even]);
        y[1] = intermediate_rate(t + odd_shift_, y[odd], y[even]);
    } else if (branch_ == Branch::separatrix && y0_[0] != 0) {
        const double u = sep_phase_ + sep_rate_ * t;
        const double sech = 1 / std::cosh(u);
        y[0] = std::copysign(sep_rate_, y0_[0]) * sech;
        y[2] = std::copysign(sep_rate_, y0_[2]) * sech;
        y[1] = std::copysign(sep_rate_, y0_[0] * y0_[2]) * std::tanh(u);
    } else {
        return w;  // at rest in the body frame: three equal moments, or a principal axis
    }
    const std::array<int, 3> user = principal_axes(inertia_);
    for (int p = 0; p < 3; ++p) w[user[p]] = handedness_ * y[p] / axes_[user[p]].scale;
    return w;
}

namespace {

// Euler's equations I ω' = (Iω) × ω: ω_i' = (I_j - I_k)/I_i ω_j ω_k, (i, j, k) cyclic.
struct EulerSystem {
    Vec3 alpha;
    explicit EulerSystem(const Vec3& I)
        : alpha{(I[1] - I[2]) / I[0], (I[2] - I[0]) / I[1], (I[0] - I[1]) / I[2]} {}
    void operator()(const Vec3& w, Vec3& dw) const {
        dw[0] = alpha[0] * w[1] * w[2];
        dw[1] = alpha[1] * w[2] * w[0];
        dw[2] = alpha[2] * w[0] * w[1];
    }
};

}  // namespace

TrajectoryBody rk4_rigid_body(const Vec3& inertia, const Vec3& omega0,
                              std::span<const double> times, double dt) {
    detail::check_body("quartic::core::rk4_rigid_body", inertia, omega0);
    detail::require_step(dt, "rk4_rigid_body");
    // In the normalized units of TorqueFreeBody (ω̂ = ω/r at τ = r t, exact powers of
    // two), so that products of rates cannot overflow or underflow.
    const Normalized n = normalized(inertia, omega0);
    // Named copies, not a structured binding: the lambda below captures them, which
    // clang 14 (the fuzz build) refuses for bindings.
    const std::array<double, 2> start = energy_and_momentum(n.I, n.w);
    const double E0 = start[0], L0 = start[1];
    std::vector<double> scaled_times(times.begin(), times.end());
    for (double& t : scaled_times) t *= n.rate;
    TrajectoryBody out;
    out.t.assign(times.begin(), times.end());
    out.omega.resize(times.size());
    out.dt = dt;
    // Compensated always: near the Dzhanibekov separatrix a plain double update has the
    // round-off floor of rk4_grid.hpp, and the rigid body is not on a hot path.
    detail::sample_rk4<detail::CompensatedRK4<Vec3>>(
        EulerSystem(n.I), n.w, scaled_times, dt * n.rate, [&](std::size_t i, const Vec3& w) {
            for (int j = 0; j < 3; ++j) out.omega[i][j] = w[j] * n.rate;
            const auto [E, L2] = energy_and_momentum(n.I, w);
            out.energy_drift = std::max(out.energy_drift, std::abs(E - E0) / E0);
            out.momentum_drift = std::max(out.momentum_drift, std::abs(L2 - L0) / L0);
        });
    return out;
}

double default_rk4_step(const Vec3& inertia, const Vec3& omega0) {
    detail::check_body("quartic::core::default_rk4_step", inertia, omega0);
    const Normalized n = normalized(inertia, omega0);
    const std::array<int, 3> user = principal_axes(n.I);
    const Vec3 I = sorted(n.I, user);
    const auto [E, L2] = energy_and_momentum(n.I, n.w);
    double C1, C3, delta = 1;
    if (I[0] == I[1] || I[1] == I[2]) {
        const std::array<double, 2> c = C1_C3_from_invariants(I, E, L2);
        C1 = c[0];
        C3 = c[1];
    } else {
        const ScaledRates s = scaled_rates(I, principal_omega(n.w, user));
        C1 = s.C1;
        C3 = s.C3;
        delta = std::abs(s.C1_minus_C3) / std::max(C1, C3);
    }
    const double nu = fastest_frequency(C1, C3);
    if (!(nu > 0)) return 1.0 / n.rate;  // equal moments without precession: ω constant
    // Calibrated by measurement against RK4 at a quarter of the step over ten periods:
    // ~1e-10 of |ω| for C1/C3 - 1 from 1e-1 to 1e-6 (1e-9 at 1e-7). As for the quartic
    // (rk4.cpp) the phase error near the separatrix grows like 1/δ, δ = |C1 - C3|/Cmax,
    // so the step shrinks like δ^(1/4) below δ0.
    // On the separatrix itself (δ = 0) the step stays that of δ = 1e-10.
    constexpr double step_per_radian = 0.007;
    constexpr double delta0 = 1e-2;
    const double near = std::pow(std::clamp(delta, 1e-10, delta0) / delta0, 0.25);
    return step_per_radian * near / nu / n.rate;
}

}  // namespace quartic::core

namespace quartic::core::detail {

void check_body(const char* fn, const Vec3& I, const Vec3& w) {
    for (double m : I)
        if (!(m > 0) || !std::isfinite(m))
            throw detail::domain_error(fn, "needs positive finite moments of inertia; got I = (",
                                       I[0], ",", I[1], ",", I[2], ")");
    for (double c : w)
        if (!std::isfinite(c))
            throw detail::domain_error(fn, "needs a finite angular velocity; got omega = (", w[0],
                                       ",", w[1], ",", w[2], ")");
    if (w[0] == 0 && w[1] == 0 && w[2] == 0)
        throw detail::domain_error(fn,
                                   "needs a nonzero angular velocity: omega(0) = 0 is a "
                                   "body at rest, with no motion to solve");
}

}  // namespace quartic::core::detail

namespace quartic::core {

std::optional<std::string> triangle_violation(const std::array<double, 3>& I) {
    for (int i = 0; i < 3; ++i) {
        const int a = std::min((i + 1) % 3, (i + 2) % 3), b = std::max((i + 1) % 3, (i + 2) % 3);
        // The excess I_i - (I_a + I_b) exactly (TwoSum; I_i - sum is exact by Sterbenz
        // wherever it could be small), against the rounding of three moments written in
        // decimal, 2⁻⁵³ (I_i + I_a + I_b): a flat body (I_i = I_a + I_b, a plate) is one
        // at any scale, whichever way its moments rounded.
        const detail::TwoTerm sum = detail::two_sum(I[a], I[b]);
        const double excess = (I[i] - sum.hi) - sum.lo;
        if (excess > 0x1p-53 * (I[i] + sum.hi)) {
            char text[160];
            (void)std::snprintf(text, sizeof text, "I%d = %.17g > I%d + I%d = %.17g", i + 1, I[i],
                                a + 1, b + 1, sum.hi);
            return std::string(text);
        }
    }
    return std::nullopt;
}

}  // namespace quartic::core
