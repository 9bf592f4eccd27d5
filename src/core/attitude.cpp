// SPDX-License-Identifier: BSD-3-Clause
#include "core/attitude.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/detail/body_checks.hpp"
#include "core/detail/clenshaw.hpp"
#include "core/detail/messages.hpp"
#include "core/detail/trapezoid_fourier.hpp"
#include "core/detail/rk4_grid.hpp"

namespace quartic::core {

// ---- small rotation algebra ------------------------------------------------------------

Matrix3 rotation_matrix(const Quaternion& q) {
    const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    const double w = q.w / n, x = q.x / n, y = q.y / n, z = q.z / n;
    return {Vec3{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
            Vec3{2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
            Vec3{2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
}

// Shepperd, J. Guidance and Control 1 (1978) 223: the largest of 4w², 4x², 4y², 4z²
// (from the trace and the diagonal) is taken by a square root, the others from the
// off-diagonal sums and differences.
Quaternion quaternion_of(const Matrix3& r) {
    const double tr = r[0][0] + r[1][1] + r[2][2];
    const std::array<double, 4> big = {1 + tr, 1 + r[0][0] - r[1][1] - r[2][2],
                                       1 - r[0][0] + r[1][1] - r[2][2],
                                       1 - r[0][0] - r[1][1] + r[2][2]};
    const int k = int(std::max_element(big.begin(), big.end()) - big.begin());
    const double s = 2 * std::sqrt(big[k]);  // 4 |component k|
    Quaternion q;
    switch (k) {
    case 0:
        q = {s / 4, (r[2][1] - r[1][2]) / s, (r[0][2] - r[2][0]) / s, (r[1][0] - r[0][1]) / s};
        break;
    case 1:
        q = {(r[2][1] - r[1][2]) / s, s / 4, (r[0][1] + r[1][0]) / s, (r[0][2] + r[2][0]) / s};
        break;
    case 2:
        q = {(r[0][2] - r[2][0]) / s, (r[0][1] + r[1][0]) / s, s / 4, (r[1][2] + r[2][1]) / s};
        break;
    default: q = {(r[1][0] - r[0][1]) / s, (r[0][2] + r[2][0]) / s, (r[1][2] + r[2][1]) / s, s / 4};
    }
    if (q.w < 0) q = {-q.w, -q.x, -q.y, -q.z};
    return q;
}

Vec3 multiply(const Matrix3& m, const Vec3& v) {
    Vec3 out{};
    for (int i = 0; i < 3; ++i) out[i] = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2];
    return out;
}

Matrix3 multiply(const Matrix3& a, const Matrix3& b) {
    Matrix3 out{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            out[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
    return out;
}

Matrix3 transpose(const Matrix3& m) {
    Matrix3 out{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) out[i][j] = m[j][i];
    return out;
}

double rotation_angle(const Matrix3& a, const Matrix3& b) {
    const Matrix3 m = multiply(transpose(a), b);
    // M = cos α 1 + sin α [u]× + (1 - cos α) u uᵀ: the axial vector of (M - Mᵀ)/2 is
    // sin α u, and (tr M - 1)/2 = cos α.
    const double sx = (m[2][1] - m[1][2]) / 2, sy = (m[0][2] - m[2][0]) / 2,
                 sz = (m[1][0] - m[0][1]) / 2;
    const double c = (m[0][0] + m[1][1] + m[2][2] - 1) / 2;
    return std::atan2(std::sqrt(sx * sx + sy * sy + sz * sz), c);
}

namespace {

constexpr const char* attitude_fn = "quartic::core::TorqueFreeAttitude";

// The trapezoid sums are accepted once every coefficient in the upper half of the
// retained range (N/4 <= n < N/2) is below this fraction of max |dφ/dt|: with geometric
// decay the aliased terms (n >= 3N/4) are then smaller still by the same factor again,
// far below rounding. 2^20 samples per period at most.
constexpr double tail_fraction = 1e-14;
constexpr int first_samples = 32;
constexpr int max_samples = 1 << 20;

double power_of_two_below(double x) { return std::ldexp(1.0, std::ilogb(x)); }

// ω is constant in the body when (Iω) × ω = 0, i.e. every (I_j - I_k) ω_j ω_k vanishes
// (Euler's equations, L&L §36); decided from the factors exactly.
bool steady_rotation(const Vec3& I, const Vec3& w) {
    for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3, k = (i + 2) % 3;
        if (!(I[j] == I[k] || w[j] == 0 || w[k] == 0)) return false;
    }
    return true;
}

// The user axis of principal axis p (1 major, 2 intermediate, 3 minor).
int user_axis_of(const TorqueFreeBody& b, int p) {
    for (const BodyAxis& a : b.axes())
        if (a.principal == p) return a.axis - 1;
    return p - 1;
}

}  // namespace

// ---- the exact attitude -----------------------------------------------------------------

TorqueFreeAttitude::TorqueFreeAttitude(const Vec3& inertia, const Vec3& omega0, double tol)
    : body_(inertia, omega0, tol), inertia_(inertia) {
    const Vec3 L{inertia[0] * omega0[0], inertia[1] * omega0[1], inertia[2] * omega0[2]};
    L_unit_ = power_of_two_below(std::max({std::abs(L[0]), std::abs(L[1]), std::abs(L[2])}));
    L_ = L_unit_ * std::hypot(L[0] / L_unit_, L[1] / L_unit_, L[2] / L_unit_);

    const bool steady = steady_rotation(inertia, omega0);
    if (steady) {
        ref_ = int(std::min_element(L.begin(), L.end(),
                                    [](double x, double y) { return std::abs(x) < std::abs(y); }) -
                   L.begin());
    } else if (body_.symmetric_axis() >= 0) {
        ref_ = body_.symmetric_axis();
    } else if (body_.branch() == Branch::separatrix) {
        solve_separatrix();
        return;
    } else {
        // The polhode circles the axis with the DC term (principal 1 when C1 > C3): the
        // reference is the other stable axis.
        ref_ = user_axis_of(body_, body_.branch() == Branch::c1_greater ? 3 : 1);
    }
    if (steady || body_.symmetric_axis() >= 0) {
        // I_b = I_c (the symmetric axis as reference) or ω constant: dφ/dt is constant.
        mean_rate_ = rate_from_omega(omega0);
        samples_ = 1;
        return;
    }
    rate_period_ = body_.T() / 2;
    fit_rate_series();
    // Coefficients kept down to tol of the mean rate.
    std::size_t last = 0;
    for (std::size_t n = 1; n < harmonics_.size() + 1; ++n)
        if (std::hypot(harmonics_[n - 1].cos_part, harmonics_[n - 1].sin_part) > tol * mean_rate_)
            last = n;
    harmonics_.resize(last);
    const double Omega = 2 * std::numbers::pi / rate_period_;
    rate_cos_.assign(last + 1, 0.0);
    rate_sin_.assign(last + 1, 0.0);
    phi_sin_.assign(last + 1, 0.0);
    phi_cos_.assign(last + 1, 0.0);
    phi_offset_ = 0;
    for (std::size_t n = 1; n <= last; ++n) {
        const RateHarmonic& h = harmonics_[n - 1];
        rate_cos_[n] = h.cos_part;
        rate_sin_[n] = h.sin_part;
        // ∫0^t (a cos nΩs + b sin nΩs) ds = (a sin nΩt + b (1 - cos nΩt)) / (nΩ).
        phi_sin_[n] = h.cos_part / (double(n) * Omega);
        phi_cos_[n] = h.sin_part / (double(n) * Omega);
        phi_offset_ += phi_cos_[n];
    }
}

// L&L eq. 37.15 with x3 -> a: |L| (I_b ω_b² + I_c ω_c²)/(I_b² ω_b² + I_c² ω_c²)
// = |l| (l_b ω_b + l_c ω_c)/(l_b² + l_c²) with l = L / L_unit (no overflow in I² ω²).
double TorqueFreeAttitude::rate_from_omega(const Vec3& w) const {
    const int b = (ref_ + 1) % 3, c = (ref_ + 2) % 3;
    const double lb = inertia_[b] * w[b] / L_unit_, lc = inertia_[c] * w[c] / L_unit_;
    return (L_ / L_unit_) * (lb * w[b] + lc * w[c]) / (lb * lb + lc * lc);
}

// Trapezoid sums of dφ/dt over one period P = T/2 at N = 32, 64, ... points, each
// doubling reusing the previous samples (the even ones).
void TorqueFreeAttitude::fit_rate_series() {
    const double P = rate_period_;
    const auto sample = [&](int j, int N) { return rate_from_omega(body_.omega(P * j / N)); };
    std::vector<double> f(first_samples);
    for (int j = 0; j < first_samples; ++j) f[j] = sample(j, first_samples);
    for (;;) {
        const int N = int(f.size());
        const detail::TrapezoidCoefficients c = detail::trapezoid_coefficients(f);
        double fmax = 0, tail = 0;
        for (double v : f) fmax = std::max(fmax, std::abs(v));
        for (int n = N / 4; n < N / 2; ++n) tail = std::max(tail, std::hypot(c.a[n], c.b[n]));
        if (tail <= tail_fraction * fmax) {
            mean_rate_ = c.a[0];
            samples_ = N;
            harmonics_.clear();
            for (int n = 1; n < N / 2; ++n) harmonics_.push_back({n, c.a[n], c.b[n]});
            return;
        }
        if (N >= max_samples)
            throw detail::domain_error(attitude_fn,
                                       "the trapezoid sums of the precession rate "
                                       "did not converge with",
                                       double(N), "points per period; T =", body_.T());
        std::vector<double> g(2 * f.size());
        for (int j = 0; j < N; ++j) {
            const auto at = static_cast<std::size_t>(j);
            g[2 * at] = f[at];
            g[2 * at + 1] = sample(2 * j + 1, 2 * N);
        }
        f.swap(g);
    }
}

double TorqueFreeAttitude::precession_rate(double t) const {
    return rate_from_omega(body_.omega(t));
}

// The separatrix closed form (see attitude.hpp): from C1 = C3, E = L²/(2 I2) and
// Σ L_i² = L², L_a² (1/I_a - 1/I2) + L_e² (1/I_e - 1/I2) = 0, so L_a² = (1 - p)(1 - v²) L²,
// L_e² = p (1 - v²) L² with p as below; v = ±tanh(√C t + u0) (the sech/tanh of
// eq:spectral_sep) and dv/dt = s √C (1 - v²), s = sign(dL_2/dt) (L&L §36).
void TorqueFreeAttitude::solve_separatrix() {
    separatrix_ = true;
    middle_ = user_axis_of(body_, 2);
    const int major = user_axis_of(body_, 1), minor = user_axis_of(body_, 3);
    const double inv2 = 1 / inertia_[middle_];
    const double p_major =
        (inv2 - 1 / inertia_[major]) / (1 / inertia_[minor] - 1 / inertia_[major]);
    // sin²θ = 1 - L_a²/L² >= p: the reference with the larger p.
    ref_ = p_major >= 0.5 ? major : minor;
    const int e = ref_ == major ? minor : major;
    sep_p_ = ref_ == major ? p_major : 1 - p_major;
    const int j = middle_, k1 = (j + 1) % 3, k2 = (j + 2) % 3;
    const double slope_sign =
        std::copysign(1.0, (inertia_[k1] - inertia_[k2]) * body_.omega(0)[k1] * body_.omega(0)[k2]);
    mean_rate_ = L_ * inv2;
    sep_gain_ = slope_sign * L_ * sep_p_ * (1 / inertia_[e] - inv2) / std::sqrt(body_.C1());
    const Vec3 w0 = body_.omega(0);
    sep_G0_ = separatrix_G(along_middle(w0));
    samples_ = 0;
}

// v = L_2/|L|, formed from l = L / L_unit (no overflow in I ω).
double TorqueFreeAttitude::along_middle(const Vec3& w) const {
    return (inertia_[middle_] * w[middle_] / L_unit_) / (L_ / L_unit_);
}

double TorqueFreeAttitude::separatrix_G(double v) const {
    const double p = sep_p_, q = 1 - p;
    return std::atan(std::clamp(v, -1.0, 1.0) * std::sqrt(q / p)) / std::sqrt(p * q);
}

namespace {

// θ = Ω r with r = t reduced to [0, P) by one fma, as a half angle for Clenshaw.
detail::HalfAngle half_angle(double t, double P) {
    const double m = std::floor(t / P);
    const double r = std::fma(-m, P, t);
    const double half = std::numbers::pi * (r / P);
    return {std::sin(half), std::cos(half)};
}

}  // namespace

double TorqueFreeAttitude::precession_rate_series(double t) const {
    if (separatrix_) return precession_rate(t);  // the closed form has no series
    if (rate_cos_.size() < 2) return mean_rate_;
    const detail::HalfAngle h = half_angle(t, rate_period_);
    return mean_rate_ + detail::clenshaw_reinsch(rate_cos_, h).C +
           detail::clenshaw_reinsch(rate_sin_, h).S;
}

double TorqueFreeAttitude::phi(double t) const {
    return separatrix_ ? phi_at(t, body_.omega(t)) : phi_at(t, Vec3{});
}

// φ at t, with ω(t) (used on the separatrix only).
double TorqueFreeAttitude::phi_at(double t, const Vec3& w) const {
    if (separatrix_) return mean_rate_ * t + sep_gain_ * (separatrix_G(along_middle(w)) - sep_G0_);
    if (phi_sin_.size() < 2) return mean_rate_ * t;
    const detail::HalfAngle h = half_angle(t, rate_period_);
    return mean_rate_ * t + detail::clenshaw_reinsch(phi_sin_, h).S -
           detail::clenshaw_reinsch(phi_cos_, h).C + phi_offset_;
}

EulerAngles TorqueFreeAttitude::euler_angles(double t) const {
    const Vec3 w = body_.omega(t);
    const int a = ref_, b = (ref_ + 1) % 3, c = (ref_ + 2) % 3;
    const double la = inertia_[a] * w[a] / L_unit_, lb = inertia_[b] * w[b] / L_unit_,
                 lc = inertia_[c] * w[c] / L_unit_;
    // L&L §37 relabelled: L_b = |L| sinθ sinψ, L_c = |L| sinθ cosψ, L_a = |L| cosθ.
    return {phi_at(t, w), std::atan2(std::hypot(lb, lc), la), std::atan2(lb, lc)};
}

// R = R_Z(φ) A P: P relabels the user's axes as (b, c, a); A = R_X(θ) R_Z(ψ) has rows
//   (n2/ρ, -n1/ρ, 0), (n3 n1/ρ, n3 n2/ρ, -ρ), (n1, n2, n3)
// with n = (L_b, L_c, L_a)/|L| and ρ = sin θ = |(n1, n2)| (sin ψ = n1/ρ, cos ψ = n2/ρ,
// cos θ = n3), so A n = e_Z: the body's L goes to |L| e_Z whatever φ is.
Matrix3 TorqueFreeAttitude::rotation_from(const Vec3& w, double phi) const {
    const int a = ref_, b = (ref_ + 1) % 3, c = (ref_ + 2) % 3;
    const double la = inertia_[a] * w[a] / L_unit_, lb = inertia_[b] * w[b] / L_unit_,
                 lc = inertia_[c] * w[c] / L_unit_;
    const double norm = std::hypot(la, lb, lc), perp = std::hypot(lb, lc);
    const double n1 = lb / norm, n2 = lc / norm, n3 = la / norm, rho = perp / norm;
    const Vec3 A0{lc / perp, -lb / perp, 0.0}, A1{n3 * lb / perp, n3 * lc / perp, -rho},
        A2{n1, n2, n3};
    const double cp = std::cos(phi), sp = std::sin(phi);
    Matrix3 R{};
    for (int j = 0; j < 3; ++j) {
        const int user = j == 0 ? b : j == 1 ? c : a;
        R[0][user] = cp * A0[j] - sp * A1[j];
        R[1][user] = sp * A0[j] + cp * A1[j];
        R[2][user] = A2[j];
    }
    return R;
}

Matrix3 TorqueFreeAttitude::rotation(double t) const {
    const Vec3 w = body_.omega(t);
    return rotation_from(w, phi_at(t, w));
}

void TorqueFreeAttitude::rotations(std::span<const double> t, std::span<Matrix3> out) const {
    if (t.size() != out.size())
        throw std::invalid_argument(
            "quartic::core::TorqueFreeAttitude::rotations: " + std::to_string(t.size()) +
            " times for " + std::to_string(out.size()) + " outputs");
    for (std::size_t i = 0; i < t.size(); ++i) out[i] = rotation(t[i]);
}

// ---- the RK4 reference -------------------------------------------------------------------

namespace {

using AttitudeState = std::array<double, 7>;  // ω1, ω2, ω3, q.w, q.x, q.y, q.z

// Euler's equations I ω' = (Iω) × ω (L&L §36) and the quaternion kinematics
// dq/dt = ½ q ⊗ (0, ω) for q carrying body to inertial coordinates (dR/dt = R [ω]×).
struct AttitudeSystem {
    Vec3 alpha;
    explicit AttitudeSystem(const Vec3& I)
        : alpha{(I[1] - I[2]) / I[0], (I[2] - I[0]) / I[1], (I[0] - I[1]) / I[2]} {}
    void operator()(const AttitudeState& s, AttitudeState& ds) const {
        const double w1 = s[0], w2 = s[1], w3 = s[2];
        ds[0] = alpha[0] * w2 * w3;
        ds[1] = alpha[1] * w3 * w1;
        ds[2] = alpha[2] * w1 * w2;
        const double qw = s[3], qx = s[4], qy = s[5], qz = s[6];
        ds[3] = -(qx * w1 + qy * w2 + qz * w3) / 2;
        ds[4] = (qw * w1 + qy * w3 - qz * w2) / 2;
        ds[5] = (qw * w2 + qz * w1 - qx * w3) / 2;
        ds[6] = (qw * w3 + qx * w2 - qy * w1) / 2;
    }
};

void check_attitude_body(const char* fn, const Vec3& I, const Vec3& w, const Quaternion& q) {
    detail::check_body(fn, I, w);
    const double n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
    if (!std::isfinite(n2) || !(n2 > 0))
        throw detail::domain_error(fn, "needs a finite nonzero start quaternion; got q0 = (", q.w,
                                   ",", q.x, ",", q.y, ",", q.z, ")");
}

double norm3(const Vec3& v) { return std::hypot(v[0], v[1], v[2]); }

}  // namespace

AttitudeTrajectory rk4_attitude(const Vec3& inertia, const Vec3& omega0, const Quaternion& q0,
                                std::span<const double> times, double dt) {
    constexpr const char* fn = "quartic::core::rk4_attitude";
    check_attitude_body(fn, inertia, omega0, q0);
    detail::require_step(dt, "rk4_attitude");
    // Normalized units as rk4_rigid_body: moments and ω divided by powers of two
    // (exact), time multiplied by the rate's; q is dimensionless.
    const double m = power_of_two_below(std::max({inertia[0], inertia[1], inertia[2]}));
    const double r = power_of_two_below(
        std::max({std::abs(omega0[0]), std::abs(omega0[1]), std::abs(omega0[2])}));
    const Vec3 I{inertia[0] / m, inertia[1] / m, inertia[2] / m};
    const double qn = std::sqrt(q0.w * q0.w + q0.x * q0.x + q0.y * q0.y + q0.z * q0.z);
    const AttitudeState start{omega0[0] / r, omega0[1] / r, omega0[2] / r, q0.w / qn,
                              q0.x / qn,     q0.y / qn,     q0.z / qn};
    const auto inertial_L = [&](const AttitudeState& s) {
        const Matrix3 R = rotation_matrix({s[3], s[4], s[5], s[6]});
        return multiply(R, Vec3{I[0] * s[0], I[1] * s[1], I[2] * s[2]});
    };
    const Vec3 L0 = inertial_L(start);
    const double L0_norm = norm3(L0);

    std::vector<double> scaled(times.begin(), times.end());
    for (double& t : scaled) t *= r;
    AttitudeTrajectory out;
    out.t.assign(times.begin(), times.end());
    out.omega.resize(times.size());
    out.orientation.resize(times.size());
    out.dt = dt;
    // Compensated, as rk4_rigid_body: near the separatrix a plain double update has the
    // round-off floor of rk4_grid.hpp.
    detail::sample_rk4<detail::CompensatedRK4<AttitudeState>>(
        AttitudeSystem(I), start, scaled, dt * r, [&](std::size_t i, const AttitudeState& s) {
            for (int j = 0; j < 3; ++j) out.omega[i][j] = s[j] * r;
            const double n = std::sqrt(s[3] * s[3] + s[4] * s[4] + s[5] * s[5] + s[6] * s[6]);
            out.orientation[i] = {s[3] / n, s[4] / n, s[5] / n, s[6] / n};
            out.norm_drift = std::max(out.norm_drift, std::abs(n - 1));
            const Vec3 L = inertial_L(s);
            const double drift = norm3({L[0] - L0[0], L[1] - L0[1], L[2] - L0[2]}) / L0_norm;
            out.momentum_drift = std::max(out.momentum_drift, drift);
        });
    return out;
}

AttitudeTrajectory rk4_attitude(const Vec3& inertia, const Vec3& omega0,
                                std::span<const double> times, double dt) {
    const TorqueFreeAttitude exact(inertia, omega0);
    return rk4_attitude(inertia, omega0, exact.orientation(0), times, dt);
}

double largest_rate(const Vec3& inertia, const Vec3& omega0) {
    detail::check_body("quartic::core::largest_rate", inertia, omega0);
    const double m = power_of_two_below(std::max({inertia[0], inertia[1], inertia[2]}));
    const double r = power_of_two_below(
        std::max({std::abs(omega0[0]), std::abs(omega0[1]), std::abs(omega0[2])}));
    const Vec3 I{inertia[0] / m, inertia[1] / m, inertia[2] / m};
    const Vec3 w{omega0[0] / r, omega0[1] / r, omega0[2] / r};
    double E2 = 0, L2 = 0, largest = 0;
    for (int i = 0; i < 3; ++i) {
        E2 += I[i] * w[i] * w[i];
        L2 += I[i] * I[i] * w[i] * w[i];
        largest += w[i] * w[i];
    }
    // Where ω_j = 0: I_a x_a + I_b x_b = 2E, I_a² x_a + I_b² x_b = L².
    for (int j = 0; j < 3; ++j) {
        const int a = (j + 1) % 3, b = (j + 2) % 3;
        if (I[a] == I[b]) continue;
        const double xa = (L2 - I[b] * E2) / (I[a] * (I[a] - I[b]));
        const double xb = (I[a] * E2 - L2) / (I[b] * (I[a] - I[b]));
        if (xa >= 0 && xb >= 0) largest = std::max(largest, xa + xb);
    }
    return r * std::sqrt(largest);
}

double default_attitude_step(const Vec3& inertia, const Vec3& omega0, double period, double span) {
    constexpr const char* fn = "quartic::core::default_attitude_step";
    if (!(span > 0) || !std::isfinite(span))
        throw detail::domain_error(fn, "needs a positive finite span; got", span);
    if (!(period > 0)) throw detail::domain_error(fn, "needs a positive period; got", period);
    const double body = default_rk4_step(inertia, omega0);
    // q turns at |ω| while ω turns in the body at the clock 2π/T: their sum bounds the
    // rates in q's derivatives.
    const double w = largest_rate(inertia, omega0) + 2 * std::numbers::pi / period;
    // Calibrated on the symmetric top (2, 2, 1), ω(0) = (1, 0.1, 0.1), over one period
    // (2π/T = 0.05): the largest angle of R_exactᵀ R_rk4 is 5.2e-4 (w h)⁴ w span (1.09e-8
    // at h = 0.02, 4.27e-7 at h = 0.05); where 2π/T ≈ |ω| (the box [1e100, 1, 2]) the sum
    // overestimates it fourfold. At most 0.1 rad a step.
    constexpr double angle_error = 5.2e-4, goal = 1e-10;
    const double turn = std::min(std::pow(goal / (angle_error * w * span), 0.25), 0.1);
    return std::min(body, turn / w);
}

}  // namespace quartic::core
