// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The attitude of a torque-free body (Landau & Lifshitz, Mechanics §37): the rotation
// R(t) carrying body coordinates to inertial ones, exact from the spectral ω(t) of
// TorqueFreeBody, and an RK4 reference integrating Euler's equations together with the
// orientation quaternion (docs/design.md §2, "Attitude of a torque-free body").
//
//   const TorqueFreeAttitude a({8, 5, 3}, {1, 0.05, 0.6});
//   Matrix3 R = a.rotation(2.5);     // R · (I ω(2.5)) = |L| e_Z
//   double phi = a.phi(2.5);         // precession angle, L&L eq. 37.15 integrated
//
// The inertial frame: Z along the constant angular momentum L (L = |L| e_Z), and φ(0) = 0,
// i.e. the inertial X axis is the line of nodes (e_Z × the reference axis, L&L §35) at
// t = 0. Any other inertial frame with Z along L differs by a fixed rotation about Z.
#include <array>
#include <span>
#include <vector>

#include <quartic/core/rigid_body.hpp>
#include <quartic/export.hpp>

namespace quartic::core {

// A 3×3 matrix by rows: m[i][j] is row i, column j.
using Matrix3 = std::array<Vec3, 3>;

// A rotation quaternion w + x i + y j + z k (Hamilton's convention; v_inertial =
// q v_body q*). Unit length where a function returns one.
struct Quaternion {
    double w = 1, x = 0, y = 0, z = 0;
};

// The rotation matrix of q / |q|.
QUARTIC_API Matrix3 rotation_matrix(const Quaternion& q);
// The unit quaternion of a rotation matrix, w >= 0 (Shepperd's method: from the largest
// of the four squared components, so no cancellation).
QUARTIC_API Quaternion quaternion_of(const Matrix3& r);
QUARTIC_API Vec3 multiply(const Matrix3& m, const Vec3& v);
QUARTIC_API Matrix3 multiply(const Matrix3& a, const Matrix3& b);
QUARTIC_API Matrix3 transpose(const Matrix3& m);
// The angle in [0, π] of the rotation aᵀ b, as atan2(|axial vector|, (tr - 1)/2), which
// keeps its relative accuracy for small angles (acos((tr - 1)/2) resolves only ~1e-8).
QUARTIC_API double rotation_angle(const Matrix3& a, const Matrix3& b);

// L&L §35 (z-x-z): R = R_Z(φ) R_X(θ) R_Z(ψ) in body coordinates relabelled (b, c, a),
// a the reference axis and (b, c, a) a cyclic order of the user's axes (right-handed).
struct EulerAngles {
    double phi = 0;    // precession about L, continuous (not reduced to [0, 2π))
    double theta = 0;  // nutation: cos θ = L_a / |L|, in (0, π)
    double psi = 0;    // proper rotation: tan ψ = L_b / L_c, in (-π, π]
};

// One term of the Fourier series of the precession rate dφ/dt = mean + Σ (cos_part
// cos(nΩt) + sin_part sin(nΩt)), Ω = 2π / rate_period().
struct RateHarmonic {
    int n = 0;
    double cos_part = 0;
    double sin_part = 0;
};

// The exact attitude. Two Euler angles come from the body components L_i = I_i ω_i(t)
// directly (L&L §37 relabelled: L_b = |L| sinθ sinψ, L_c = |L| sinθ cosψ,
// L_a = |L| cosθ); the precession rate (L&L eq. 37.15 relabelled)
//     dφ/dt = |L| (I_b ω_b² + I_c ω_c²) / (I_b² ω_b² + I_c² ω_c²)
// depends on ω_b², ω_c² only, which repeat after T/2 (T the Dzhanibekov period), so
// φ(t) = mean_rate · t + a Fourier series of period T/2 (zero at t = 0). Its coefficients
// are trapezoidal sums of the spectral ω over one period, the sample count doubled from
// 32 until the upper half of the retained spectrum is below 1e-14 of the rate (the sums
// converge geometrically for this periodic analytic integrand, so aliasing is then far
// below rounding). R itself is algebraic in L/|L| (no trigonometry besides φ).
//
// The reference axis a: the stable axis the polhode does not circle (the odd stable axis:
// principal 3 when C1 > C3, principal 1 when C3 > C1; the polhode circles the axis with
// the DC term), where sin θ stays away from zero. A symmetric top takes its symmetric
// axis (θ constant, dφ/dt = |L|/I⊥, L&L §33); a body whose ω is constant (a steady spin
// about a principal axis, or three equal moments) takes the axis with the smallest |L_a|
// and precesses uniformly at |ω|.
//
// On the separatrix C1 = C3 itself (T = ∞) the rate is not periodic but has a closed form:
// energy and momentum fix L_a² : L_e² (e the other non-intermediate axis) and give
// L_a² + L_e² = |L|² (1 - v²) with v = L_2/|L| = ±tanh(√C t + u0), so (with σ = 1 - v²,
// p = (1/I2 - 1/I_a)/(1/I_e - 1/I_a), dv/dt = ±√C σ)
//     dφ/dt = |L|/I2 + |L| p (1/I_e - 1/I2) σ / (1 - (1 - p) σ),
//     φ(t) = |L| t / I2 + K [G(v(t)) - G(v(0))],  G(v) = atan(v √((1-p)/p)) / √(p(1-p)),
// K = ±|L| p (1/I_e - 1/I2)/√C; the reference is the major or minor axis, whichever
// keeps sin²θ >= max(p, 1 - p) >= 1/2. There mean_rate() is the limit |L|/I2 and
// rate_period() is 0. Throws DomainError for a bad body (as TorqueFreeBody).
//
// Accuracy (tests/core/test_attitude.cpp): R(t) within 4.1e-14 (rotation angle) of an
// mpmath integration of ω and q at 30 digits up to 2.1 periods, from far from the
// separatrix to 1e-6 of it and on it; R(t) I ω(t) = |L| e_Z to 5.1e-13 of |L| over ten
// periods (the spectral ω's own |L(t)|). Construction 0.05-1 ms (32-1024 samples of ω);
// rotation(t) 0.25-3.7 µs, mostly the spectral ω(t).
class QUARTIC_API TorqueFreeAttitude {
public:
    TorqueFreeAttitude(const Vec3& inertia, const Vec3& omega0, double tol = 1e-16);

    const TorqueFreeBody& body() const { return body_; }
    const Vec3& inertia() const { return inertia_; }
    double angular_momentum() const { return L_; }   // |L|
    int reference_axis() const { return ref_ + 1; }  // the user's axis a, 1..3

    double mean_rate() const { return mean_rate_; }      // <dφ/dt>
    double rate_period() const { return rate_period_; }  // T/2; 0 when the rate is constant
    const std::vector<RateHarmonic>& rate_harmonics() const { return harmonics_; }
    // Trapezoid points per period used (1: a constant rate; 0: the separatrix closed form).
    int samples() const { return samples_; }

    // dφ/dt from ω(t) directly (eq. 37.15), and from the series.
    double precession_rate(double t) const;
    double precession_rate_series(double t) const;
    double phi(double t) const;
    EulerAngles euler_angles(double t) const;

    Matrix3 rotation(double t) const;  // body -> inertial
    Quaternion orientation(double t) const { return quaternion_of(rotation(t)); }
    // R at many times: out[i] = rotation(t[i]) (equal sizes, else std::invalid_argument).
    void rotations(std::span<const double> t, std::span<Matrix3> out) const;

private:
    double rate_from_omega(const Vec3& w) const;
    double phi_at(double t, const Vec3& w) const;
    void solve_separatrix();
    void fit_rate_series();
    Matrix3 rotation_from(const Vec3& w, double phi) const;

    TorqueFreeBody body_;
    Vec3 inertia_{};
    double L_ = 0;       // |L|
    double L_unit_ = 1;  // a power of two near |L|: l = L / L_unit_ is of order one
    int ref_ = 2;        // reference axis a (0-based user axis); b = a+1, c = a+2 mod 3
    double mean_rate_ = 0;
    double rate_period_ = 0;
    int samples_ = 0;
    std::vector<RateHarmonic> harmonics_;
    std::vector<double> rate_cos_, rate_sin_;  // [0, a_1, ...], [0, b_1, ...] for Clenshaw
    // φ's periodic part Σ (A_n sin nθ - B_n cos nθ) + Σ B_n, laid out for Clenshaw.
    std::vector<double> phi_sin_, phi_cos_;
    double phi_offset_ = 0;  // Σ B_n, so that φ(0) = 0
    // The separatrix: v = I_mid ω_mid / |L|, φ = mean_rate t + sep_gain_ (G(v) - sep_G0_).
    bool separatrix_ = false;
    int middle_ = 1;
    double sep_p_ = 0.5, sep_gain_ = 0, sep_G0_ = 0;
    double separatrix_G(double v) const;
    double along_middle(const Vec3& w) const;
};

struct AttitudeTrajectory {
    std::vector<double> t;
    std::vector<Vec3> omega;              // in the user's order
    std::vector<Quaternion> orientation;  // body -> inertial, normalized on output
    double dt = 0;
    double momentum_drift = 0;  // max |R(t) I ω(t) - L(0)| / |L| over the samples
    double norm_drift = 0;      // max | |q(t)| - 1 | of the integrated (unnormalized) q
};

// RK4 reference (Boost.Odeint runge_kutta4 through integrate_n_steps, fixed steps, the
// compensated update and exact sample landing of rk4_grid.hpp): Euler's equations
// I ω' = (Iω) × ω together with dq/dt = ½ q ⊗ (0, ω) from q(0) = q0 (normalized),
// sampled at `times` (any order, negative backwards). The state is not renormalized
// during the integration: |q| is then a free check of the integrator (its drift is
// O(dt⁴), the order of the method's own error), and renormalizing would hide that; the
// orientation is reported as q/|q| (the nearest rotation). Throws DomainError for a bad
// body (as TorqueFreeBody), a non-finite or zero q0, or a bad step.
QUARTIC_API AttitudeTrajectory rk4_attitude(const Vec3& inertia, const Vec3& omega0,
                                            const Quaternion& q0, std::span<const double> times,
                                            double dt);
// The same from the exact attitude's start, R(0) with L along Z.
QUARTIC_API AttitudeTrajectory rk4_attitude(const Vec3& inertia, const Vec3& omega0,
                                            std::span<const double> times, double dt);

// The largest |ω(t)| along the torque-free motion: Σ ω_i² is linear in the squares, which
// the energy and |L|² confine to a segment (x_i = ω_i² >= 0), and the motion runs over the
// whole of it; so the largest value lies where one component vanishes (|ω| is constant
// for a symmetric top). Computed from the invariants, in power-of-two units.
QUARTIC_API double largest_rate(const Vec3& inertia, const Vec3& omega0);

// A step for rk4_attitude over [0, span] that keeps the attitude within ~1e-10 rad
// (docs/design.md §2, "RK4 references"): the body's default_rk4_step for ω, shortened where
// the body turns faster than ω changes (a symmetric top, a near-sphere, a thin rod), so
// that the quaternion's phase error, about 5.2e-4 (w h)⁴ w span for w = largest_rate +
// 2π/period (period: the body's T, +inf on the separatrix), stays below 1e-10. Throws
// DomainError for a bad body, a non-positive period or span.
QUARTIC_API double default_attitude_step(const Vec3& inertia, const Vec3& omega0, double period,
                                         double span);

}  // namespace quartic::core
