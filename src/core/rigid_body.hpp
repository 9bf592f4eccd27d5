// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Torque-free rigid-body rotation as three physical quartics (paper Section 4 and its
// Method: eq:asym_euler, eq:C1C3, eq:proof_space_class, eq:Dzhanibekov_period).
#include <string>
#include <optional>
#include <array>
#include <span>
#include <string_view>
#include <vector>

#include <quartic/core/motion.hpp>
#include <quartic/export.hpp>

namespace quartic::core {

using Vec3 = std::array<double, 3>;

// "C1>C3", "C3>C1", "separatrix", "constant" (ω constant: three equal moments, or a
// symmetric body spinning about a principal axis).
enum class Branch { c1_greater, c3_greater, separatrix, constant };
QUARTIC_API std::string_view to_string(Branch b);

// Principal moments of a body satisfy the triangle inequality, each at most the sum of
// the other two (I1 = ∫(y² + z²) dm ≤ I2 + I3 = ∫(x² + y² + 2z²) dm). nullopt when
// they do, else what fails ("I1 = 10 > I2 + I3 = 3"); the axes in the given order. The
// comparison is exact and relative: an excess within the rounding of the three moments
// (2⁻⁵³ of their sum) is a flat body, at any scale.
QUARTIC_API std::optional<std::string> triangle_violation(const std::array<double, 3>& I);

// One body axis, in the order the user gave the moments.
struct BodyAxis {
    int axis = 0;       // 1, 2, 3 in the user's order
    int principal = 0;  // 1 (major), 2 (intermediate), 3 (minor) after sorting
    double scale = 1;   // y = scale * ω (eq:asym_euler scalings, signed; 0 for
                        // the equal pair of a symmetric top)
    Quartic quartic;    // c4 = ±1/2 and c2 of the Method (symmetric top: the
                        // harmonic c4 = 0, c2 = Ω²/2 in units of ω)
    double energy = 0;  // the Method's ℰ
    SpectralParams params;
    bool odd_parity = true;           // false on the even_dc branch
    double dc = 0;                    // in units of ω (an equilibrium: its constant value)
    std::vector<Harmonic> harmonics;  // canonical-phase coefficients in units of ω
};

// The exact motion for moments in any order and any ω(0) != 0. I1 > I2 > I3 after
// sorting; when that sorting is an odd permutation of the user's axes the principal
// frame is left-handed and ω is negated there, since eq:asym_euler holds in a
// right-handed frame only. The stable axis on the odd branch (3 when C1 > C3, 1 when
// C3 > C1) is Motion::canonical of its quartic at the exact ℰ, placed by the sign and
// time shift of Motion::from_state; the even_dc axis follows from
// y_e² = |C1 - C3| + y_o² and the intermediate one from eq:asym_euler (y2 = -y_o'/y_e),
// or on the plateau (y_o² <= C_o/2) from y2² = C_o - y_o², C_o = C3 or C1.
// Every axis's parameters come from the exact invariants of eq:proof_space_class
// (ℰ and D = c2² + 2ℰ from C1, C3 and C1 - C3), not from a state: the intermediate
// axis's energy sits (C1 - C3)²/8 below its barrier top, a gap the rounded c2 and ℰ
// cannot carry near the separatrix. C1 = C3 is the sech/tanh separatrix in closed
// form; a steady spin about the major or minor axis is constant. Two
// equal moments give the symmetric top, solved exactly (one harmonic at the precession
// rate); three equal moments give a constant ω. Throws DomainError for non-positive or
// non-finite moments, or ω(0) = 0 or not finite.
class QUARTIC_API TorqueFreeBody {
public:
    TorqueFreeBody(const Vec3& inertia, const Vec3& omega0, double tol = 1e-16);
    // The same body where ω(0) is the rounding of a state whose distance to the
    // separatrix, δ = 2 I2 E/L² - 1 (I2 the intermediate moment), is known: C1 - C3 =
    // -δ L² (I1 - I3)/(I1 I2 I3) (eq:C1C3) is taken from δ, not from the rounded ω(0),
    // which carries δ only to ~1e-16 absolute. Every quantity that depends on the
    // distance (branch, T, the spectra, ω(t)) then has δ's own relative accuracy. Two
    // equal moments ignore δ.
    static TorqueFreeBody at_distance(const Vec3& inertia, const Vec3& omega0, double delta,
                                      double tol = 1e-16);

    double E() const { return E_; }    // kinetic energy ½ Σ I ω²
    double L2() const { return L2_; }  // Σ I² ω²
    double C1() const { return C1_; }  // y1² + y2²
    double C3() const { return C3_; }  // y2² + y3²
    double T() const { return T_; }    // eq:Dzhanibekov_period; +inf at the separatrix
    double Omega0() const { return Omega0_; }
    Branch branch() const { return branch_; }
    const std::array<BodyAxis, 3>& axes() const { return axes_; }

    Vec3 omega(double t) const;  // ω(t), in the user's order

    // Symmetric top (two equal moments): the user axis of the odd moment, else -1.
    int symmetric_axis() const { return symmetric_axis_; }
    // Symmetric top: the rate (I - I_s) ω_s / I at which the other two components rotate.
    double precession_rate() const;

private:
    TorqueFreeBody(const Vec3& inertia, const Vec3& omega0, double tol, double delta);
    void solve_asymmetric(double tol, double delta);
    void solve_separatrix(double tol);
    void solve_symmetric(double tol);
    void rescale_outputs();
    void refine_shift(const Quartic& u, double x0, double v0);
    Vec3 scaled_omega(double t) const;  // ω̂ at scaled time, in the scaled units
    double intermediate_rate(double tau, double y_odd, double y_even) const;

    // Moments and ω(0) divided by powers of two that bring their largest into [1, 2);
    // rate_ is the divisor of ω, so ω(t) = rate_ ω̂(rate_ t).
    Vec3 inertia_{}, omega0_{};
    double rate_ = 1;
    double E_ = 0, L2_ = 0, C1_ = 0, C3_ = 0, T_ = 0, Omega0_ = 0;
    Branch branch_ = Branch::separatrix;
    std::array<BodyAxis, 3> axes_{};
    // Asymmetric, C1 != C3: the canonical motion of the odd stable axis at its exact ℰ,
    // placed by the sign and time shift of Motion::from_state; the other two follow
    // from it, C1 - C3 and eq:asym_euler.
    std::vector<Motion> motions_;
    int odd_sign_ = 1;
    double odd_shift_ = 0;
    double C1_minus_C3_ = 0;      // exact to rounding, scaled units
    std::array<int, 3> order_{};  // principal index (0, 1, 2) of each user axis
    double handedness_ = 1;       // -1 when sorting the moments reflects the frame
    Vec3 y0_{};                   // scaled rates at t = 0 (principal order)
    double sep_rate_ = 0;         // separatrix: sqrt(C1) = sqrt(C3)
    double sep_phase_ = 0;        // separatrix: the phase u0 of the sech/tanh at t = 0
    double precession_ = 0;       // symmetric top: rate of the pair's rotation
    int symmetric_axis_ = -1;     // symmetric top: the user axis of the odd moment
};

struct TrajectoryBody {
    std::vector<double> t;
    std::vector<Vec3> omega;  // in the user's order
    double dt = 0;
    double energy_drift = 0;    // max |E(t) - E(0)| / E(0)
    double momentum_drift = 0;  // max |L²(t) - L²(0)| / L²(0)
};

// Euler's equations I ω' = (Iω) × ω with RK4 (compensated summation, rk4_grid.hpp),
// sampled at `times` (any order, negative backwards, each hit exactly). Throws
// DomainError for a bad body (as TorqueFreeBody) or a non-positive or non-finite dt.
QUARTIC_API TrajectoryBody rk4_rigid_body(const Vec3& inertia, const Vec3& omega0,
                                          std::span<const double> times, double dt);
// A step keeping the RK4 error near 1e-10 of |ω| over ten periods: 0.007/ν with
// ν = sqrt(4 Cmax + Cmin) the fastest local frequency, shrunk like δ^(1/4) within
// δ = |C1 - C3|/Cmax < 0.01 of the separatrix (δ = 1e-10 on it). For a constant ω
// (any step is exact) 1/max|ω|.
QUARTIC_API double default_rk4_step(const Vec3& inertia, const Vec3& omega0);

}  // namespace quartic::core
