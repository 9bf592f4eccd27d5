#pragma once
// Torque-free rigid-body rotation as three physical quartics (paper Section 4 and its
// Method: eq:asym_euler, eq:C1C3, eq:proof_space_class, eq:Dzhanibekov_period).
#include <array>
#include <span>
#include <vector>

#include "core/motion.hpp"

namespace quartic::core {

using Vec3 = std::array<double, 3>;

enum class Branch { c1_greater, c3_greater, separatrix };  // "C1>C3", "C3>C1", "separatrix"
std::string_view to_string(Branch b);

// One body axis, in the order the user gave the moments.
struct BodyAxis {
    int axis = 0;              // 1, 2, 3 in the user's order
    int principal = 0;         // 1 (major), 2 (intermediate), 3 (minor) after sorting
    double scale = 1;          // y = scale * ω (eq:asym_euler scalings, signed)
    Quartic quartic;           // c4 = ±1/2 and c2 of the Method
    double energy = 0;         // the Method's ℰ
    SpectralParams params;
    bool odd_parity = true;    // false on the even_dc branch
    double dc = 0;             // in units of ω
    std::vector<Harmonic> harmonics;  // canonical-phase coefficients in units of ω
};

// The exact motion for moments in any order and any ω(0) != 0. I1 > I2 > I3 after
// sorting; two equal moments give the symmetric top, solved exactly (one harmonic at
// the precession rate); three equal moments give a constant ω. Throws DomainError for
// non-positive or non-finite moments, or ω(0) = 0.
class TorqueFreeBody {
public:
    TorqueFreeBody(const Vec3& inertia, const Vec3& omega0, double tol = 1e-16);

    double E() const { return E_; }    // kinetic energy ½ Σ I ω²
    double L2() const { return L2_; }  // Σ I² ω²
    double C1() const { return C1_; }  // y1² + y2²
    double C3() const { return C3_; }  // y2² + y3²
    double T() const { return T_; }    // eq:Dzhanibekov_period; +inf at the separatrix
    double Omega0() const { return Omega0_; }
    Branch branch() const { return branch_; }
    const std::array<BodyAxis, 3>& axes() const { return axes_; }

    Vec3 omega(double t) const;  // ω(t), in the user's order

private:
    // Implementation state (per-axis motions, permutation, symmetric-top data).
    struct State;
    Vec3 inertia_{}, omega0_{};
    double E_ = 0, L2_ = 0, C1_ = 0, C3_ = 0, T_ = 0, Omega0_ = 0;
    Branch branch_ = Branch::separatrix;
    std::array<BodyAxis, 3> axes_{};
    std::vector<Motion> motions_;     // one per principal axis, when asymmetric
    std::array<int, 3> order_{};      // principal index of each user axis
    double precession_ = 0;           // symmetric top: rate of (ω1, ω2) rotation
    int symmetric_axis_ = -1;         // symmetric top: the user axis of the odd moment
};

struct TrajectoryBody {
    std::vector<double> t;
    std::vector<Vec3> omega;      // in the user's order
    double dt = 0;
    double energy_drift = 0;      // max |E(t) - E(0)| / E(0)
    double momentum_drift = 0;    // max |L²(t) - L²(0)| / L²(0)
};

// Euler's equations I ω' = (Iω) × ω with RK4, sampled at `times` (any order).
TrajectoryBody rk4_rigid_body(const Vec3& inertia, const Vec3& omega0,
                              std::span<const double> times, double dt);
double default_rk4_step(const Vec3& inertia, const Vec3& omega0);

}  // namespace quartic::core
