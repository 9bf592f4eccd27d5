// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Inertia modulation (sec:spacecraft, "Control via inertia modulation"): a torque-free
// body whose masses move symmetrically along a principal axis (a body family of
// body_family.hpp) on a schedule p(t), so the principal axes stay fixed and only the
// moments change. L is fixed in space, so in the body frame d(I ω)/dt + ω × (I ω) = 0:
//
//   I ω' = −İ ω − ω × (I ω),    dE/dt = −½ ωᵀ İ ω    (docs/design.md §2, "Inertia modulation")
//
// and at every instant the body has the taxonomy of the torque-free body with the moments
// of that instant (eq:C1C3, eq:Dzhanibekov_period, eq:proof_space_class).
//
//   const ShapeSchedule s(BodyFamily::appendage(Sweep::tip_mass_pair, {5, 4, 2}, 1, 0.25, 0,
//                                               SpinHold::omega, {1, 0, 0}),
//                         {{2, 6, 1, 2, Ramp::smoothstep}});
//   const ModulatedTrajectory r = rk4_modulated_body(s, {1, 0.01, 0.01}, times, 1e-3);
#include <array>
#include <span>
#include <string_view>
#include <vector>

#include <quartic/core/attitude.hpp>
#include <quartic/core/body_family.hpp>
#include <quartic/core/rigid_body.hpp>
#include <quartic/export.hpp>

namespace quartic::core {

// How a segment moves the parameter over s = (t − t0)/(t1 − t0) ∈ [0, 1]: s, 3s² − 2s³
// (no jerk of the rate at the ends) or (1 − cos πs)/2.
enum class Ramp { linear, smoothstep, cosine };
QUARTIC_API std::string_view to_string(Ramp r);

// The parameter goes from p0 to p1 over [t0, t1].
struct Deployment {
    double t0 = 0, t1 = 1;
    double p0 = 0, p1 = 0;
    Ramp ramp = Ramp::smoothstep;
};

// A family's parameter on a schedule: the first segment's p0 before it, each segment's
// ramp over its interval, its p1 until the next. Throws DomainError for an energy sweep
// (it moves no mass), no segment, a segment with t1 <= t0 or t0 < 0, segments out of order
// or overlapping, a jump (p0 of a segment other than p1 of the one before), or an end
// parameter outside the family's geometry.
class QUARTIC_API ShapeSchedule {
public:
    ShapeSchedule(BodyFamily family, std::vector<Deployment> segments);

    double parameter(double t) const;
    double parameter_rate(double t) const;  // dp/dt
    Vec3 moments(double t) const;
    Vec3 moments_rate(double t) const;  // İ = (dI/dp) (dp/dt)
    const std::vector<Deployment>& segments() const { return segments_; }

    // A stretch of time on which p(t) is one smooth function: a segment's ramp (segment
    // >= 0, its formula used a little beyond its ends too, as an RK4 stage may land there)
    // or a constant parameter (segment -1).
    struct Piece {
        double a = 0, b = 0;
        int segment = -1;
        double held = 0;  // the parameter of a constant piece
    };
    // The pieces that cover [0, end], cut at every t0 and t1.
    std::vector<Piece> pieces(double end) const;
    Vec3 moments_on(const Piece& piece, double t) const;
    Vec3 moments_rate_on(const Piece& piece, double t) const;
    const BodyFamily& family() const { return family_; }

private:
    BodyFamily family_;
    std::vector<Deployment> segments_;
};

struct ModulatedTrajectory {
    std::vector<double> t;
    std::vector<Vec3> omega, moments;  // in the user's order
    // ∫₀ᵗ −½ ωᵀ İ ω dt', integrated with ω (the work of the internal forces).
    std::vector<double> work;
    // Body to inertial (normalized on output), from R(0) of the torque-free body at the
    // start (TorqueFreeAttitude: L along the inertial Z axis), so R(t) I(t) ω(t) = |L| e_Z.
    std::vector<Quaternion> orientation;
    double dt = 0;  // the largest step used
};

// RK4 (compensated, rk4_grid.hpp) of I ω' = −İ ω − ω × (I ω) from ω(0) = omega0, with
// the attitude dq/dt = ½ q ⊗ (0, ω) (not renormalized while integrating, as rk4_attitude),
// sampled at `times` (non-negative, increasing). The run is cut at every t0 and t1 of
// the schedule, each piece in whole steps of at most dt, so that no step straddles a
// corner of a linear ramp. Throws DomainError for a bad dt, times or start.
QUARTIC_API ModulatedTrajectory rk4_modulated_body(const ShapeSchedule& schedule,
                                                   const Vec3& omega0,
                                                   std::span<const double> times, double dt);

// The taxonomy of the torque-free body with moments I at the state ω, at one instant.
// Two equal moments are a symmetric top, found by the same formulas (k = 0 there).
struct InstantTaxonomy {
    double E = 0, L2 = 0, C1 = 0, C3 = 0;
    double delta = 0;  // 2 E I_mid / L² − 1 (I_mid the median moment): < 0 toward the major axis
    double T = 0;      // eq:Dzhanibekov_period; +inf at the separatrix
    double Omega0 = 0;
    double k = 0;  // √(Cmin / Cmax), the modulus of the shared clock
    // The user axis 1..3 of each rank at this instant: major, intermediate, minor.
    std::array<int, 3> by_rank{1, 2, 3};
    // The axis that carries the DC term (the axis L circulates): the major one for δ < 0,
    // the minor one for δ > 0; 0 at the separatrix, |δ| <= the tolerance.
    int dc_axis = 0;
    int dc_rank = 0;  // 1 (major) or 3 (minor); 0 at the separatrix
};
QUARTIC_API InstantTaxonomy instant_taxonomy(const Vec3& inertia, const Vec3& omega,
                                             double separatrix_tolerance);

// The largest |L_mid| / |L| on the torque-free orbit of (I, ω), L_mid = I_mid ω_mid about
// the median moment: where the other non-DC component vanishes, L_mid² = (2 E I_max − L²)
// I_mid / (I_max − I_mid) or (L² − 2 E I_min) I_mid / (I_mid − I_min), the smaller one
// (the orbit reaches that one); 1 on the separatrix. Squared it is 1 − f, f ∈ [0, 1] the
// state's place between the separatrix (0) and the pure spin about its stable axis (1):
// f = |δ| I_max / (I_max − I_mid) for δ < 0, δ I_min / (I_mid − I_min) for δ > 0.
QUARTIC_API double flip_amplitude(const Vec3& inertia, const Vec3& omega);

// The Dzhanibekov flips of a sampled motion (docs/design.md §2, "Inertia modulation"): the
// sign changes of L_mid = I_mid ω_mid (the intermediate axis of each sample's moments),
// placed by linear interpolation between samples, that lie between two extremes of
// |L_mid| / |L| of at least `level`: the largest since the sign change before (or the
// start) and the largest until the next (or the end). The intermediate axis swings from
// near +L to near −L; a wobble about a stable axis whose flip_amplitude is below the
// level has none. Throws DomainError for spans of different lengths or a level outside
// (0, 1).
QUARTIC_API std::vector<double> flip_times(std::span<const double> t, std::span<const Vec3> moments,
                                           std::span<const Vec3> omega, double level);

}  // namespace quartic::core
