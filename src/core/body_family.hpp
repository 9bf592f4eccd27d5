// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Families of rigid bodies swept over one design parameter, for the harmonic map of
// sec:spacecraft ("Control via inertia modulation"): a point mass moved along a body
// axis, a symmetric appendage extended, or the energy swept through the Dzhanibekov
// separatrix E = L²/(2 I2). Moments follow from the geometry by the parallel-axis
// theorem: a point mass m at distance d on body axis a adds m d² to the moments about
// the two other axes and nothing about a itself.
//
//   const BodyFamily f = BodyFamily::moving_mass({3, 2, 1}, 3, 0.1, SpinHold::momentum,
//                                                {1.0, 0.0, 0.2});
//   const FamilyMember m = f.at(0.5);  // mass 0.1 at 0.5 on axis 3: I = (3.025, 2.025, 1)
#include <string_view>

#include <quartic/core/rigid_body.hpp>
#include <quartic/export.hpp>

namespace quartic::core {

// Body axes are numbered 1, 2, 3 in the order the moments are given. Each function
// throws DomainError for an axis outside 1..3, a negative mass or length, or non-finite
// input.

// A point mass m at distance d from the centre of mass on `axis`: + m d² on the two
// other moments. (The shift of the centre of mass, of relative order m/M, is neglected:
// think of a balanced pair, or a mass small against the body's.)
QUARTIC_API Vec3 with_point_mass(const Vec3& moments, int axis, double mass, double distance);

// A pair of thin uniform rods of mass m each along ±axis, from the hub radius r0 out to
// r0 + L: each adds ∫ (m/L) r² dr = m (r0² + r0 L + L²/3) to the two other moments.
QUARTIC_API Vec3 with_rod_pair(const Vec3& moments, int axis, double rod_mass, double hub_radius,
                               double length);

// A pair of point masses m at ±(r0 + L) on `axis`: + 2 m (r0 + L)² on the two others.
QUARTIC_API Vec3 with_tip_mass_pair(const Vec3& moments, int axis, double mass, double hub_radius,
                                    double length);

// ω(0) in the plane of the major and minor axes (no intermediate component) with
// |L| = momentum and the energy ratio 2 E I2 / L² = ratio, which must lie strictly
// between I2/I1 and I2/I3; ratio = 1 is the separatrix. Moments in any order, distinct.
QUARTIC_API Vec3 omega_for_energy_ratio(const Vec3& moments, double ratio, double momentum);

// The energy ratio 2 E I2 / L² of a state (I2 the median moment).
QUARTIC_API double energy_ratio(const Vec3& moments, const Vec3& omega);

enum class Sweep { moving_mass, rod_pair, tip_mass_pair, energy_ratio };
QUARTIC_API std::string_view to_string(Sweep s);

// What stays fixed while the moments change: ω itself, or the body-frame angular
// momentum h = I ω (as when masses move slowly inside a torque-free body).
enum class SpinHold { omega, momentum };
QUARTIC_API std::string_view to_string(SpinHold h);

struct FamilyMember {
    double parameter = 0;
    Vec3 inertia{};
    Vec3 omega0{};
};

class QUARTIC_API BodyFamily {
public:
    // Parameter: the distance d of the mass on `axis`.
    static BodyFamily moving_mass(const Vec3& base, int axis, double mass, SpinHold hold,
                                  const Vec3& spin);
    // Parameter: the length L of each rod (rods) or of each arm to its tip mass.
    static BodyFamily appendage(Sweep shape, const Vec3& base, int axis, double mass,
                                double hub_radius, SpinHold hold, const Vec3& spin);
    // Parameter: the energy ratio 2 E I2 / L² at fixed moments and |L| = momentum.
    static BodyFamily energy_sweep(const Vec3& moments, double momentum);

    // The body at parameter p (DomainError for a p outside its geometry, e.g. a
    // negative length, or an energy ratio outside (I2/I1, I2/I3)).
    FamilyMember at(double p) const;
    // dI/dp at p, the moments' rate per unit of the parameter (an energy sweep: zero).
    Vec3 moments_derivative(double p) const;

    Sweep sweep() const { return sweep_; }
    // "distance", "length", "energy ratio".
    std::string_view parameter_name() const;

private:
    BodyFamily() = default;
    Vec3 moments_at(double p) const;

    Sweep sweep_ = Sweep::moving_mass;
    Vec3 base_{};
    int axis_ = 1;
    double mass_ = 0;
    double hub_ = 0;
    SpinHold hold_ = SpinHold::omega;
    Vec3 spin_{};          // ω (hold omega) or h = I ω (hold momentum)
    double momentum_ = 1;  // energy sweep: |L|
};

}  // namespace quartic::core
