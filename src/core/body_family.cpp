// SPDX-License-Identifier: BSD-3-Clause
#include "core/body_family.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/detail/messages.hpp"

namespace quartic::core {

namespace {

constexpr const char* family_fn = "quartic::core::BodyFamily";

void check_axis(const char* fn, int axis) {
    if (axis < 1 || axis > 3)
        throw detail::domain_error(fn, "needs a body axis 1, 2 or 3; got",
                                   static_cast<double>(axis));
}

void check_nonnegative(const char* fn, const char* what, double x) {
    if (!(x >= 0) || !std::isfinite(x))
        throw detail::domain_error(fn, "needs a finite non-negative", what, "; got", x);
}

void check_appendage(const char* fn, int axis, double mass, double hub_radius, double length) {
    check_axis(fn, axis);
    check_nonnegative(fn, "mass", mass);
    check_nonnegative(fn, "hub radius", hub_radius);
    check_nonnegative(fn, "length", length);
}

void check_moments(const char* fn, const Vec3& I) {
    for (double m : I)
        if (!(m > 0) || !std::isfinite(m))
            throw detail::domain_error(fn, "needs positive finite moments; got I = (", I[0], ",",
                                       I[1], ",", I[2], ")");
}

// `added` on the two moments other than `axis` (1-based).
Vec3 add_off_axis(Vec3 I, int axis, double added) {
    for (int i = 0; i < 3; ++i)
        if (i != axis - 1) I[i] += added;
    return I;
}

// The user indices of the largest, median and smallest moment.
struct Ranked {
    int major = 0, middle = 1, minor = 2;
};
Ranked rank(const Vec3& I) {
    std::array<int, 3> idx{0, 1, 2};
    std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return I[a] > I[b]; });
    return {idx[0], idx[1], idx[2]};
}

}  // namespace

Vec3 with_point_mass(const Vec3& moments, int axis, double mass, double distance) {
    constexpr const char* fn = "quartic::core::with_point_mass";
    check_axis(fn, axis);
    check_nonnegative(fn, "mass", mass);
    if (!std::isfinite(distance))
        throw detail::domain_error(fn, "needs a finite distance; got", distance);
    return add_off_axis(moments, axis, mass * distance * distance);
}

Vec3 with_rod_pair(const Vec3& moments, int axis, double rod_mass, double hub_radius,
                   double length) {
    check_appendage("quartic::core::with_rod_pair", axis, rod_mass, hub_radius, length);
    const double r0 = hub_radius, L = length;
    return add_off_axis(moments, axis, 2 * rod_mass * (r0 * r0 + r0 * L + L * L / 3));
}

Vec3 with_tip_mass_pair(const Vec3& moments, int axis, double mass, double hub_radius,
                        double length) {
    check_appendage("quartic::core::with_tip_mass_pair", axis, mass, hub_radius, length);
    const double r = hub_radius + length;
    return add_off_axis(moments, axis, 2 * mass * r * r);
}

Vec3 omega_for_energy_ratio(const Vec3& moments, double ratio, double momentum) {
    constexpr const char* fn = "quartic::core::omega_for_energy_ratio";
    check_moments(fn, moments);
    if (!(momentum > 0) || !std::isfinite(momentum))
        throw detail::domain_error(fn, "needs a positive finite |L|; got", momentum);
    const Ranked r = rank(moments);
    const double I1 = moments[r.major], I2 = moments[r.middle], I3 = moments[r.minor];
    if (!(ratio > I2 / I1 && ratio < I2 / I3))
        throw detail::domain_error(fn, "needs an energy ratio 2 E I2/L^2 strictly between I2/I1 =",
                                   I2 / I1, "and I2/I3 =", I2 / I3, "; got", ratio);
    // L² = I1² ω1² + I3² ω3² and 2E = I1 ω1² + I3 ω3² = ratio L²/I2, solved for ω1², ω3².
    const double L2 = momentum * momentum;
    Vec3 w{0, 0, 0};
    w[r.major] = std::sqrt(L2 * (1 - ratio * I3 / I2) / (I1 * (I1 - I3)));
    w[r.minor] = std::sqrt(L2 * (ratio * I1 / I2 - 1) / (I3 * (I1 - I3)));
    return w;
}

double energy_ratio(const Vec3& moments, const Vec3& omega) {
    double twoE = 0, L2 = 0;
    for (int i = 0; i < 3; ++i) {
        twoE += moments[i] * omega[i] * omega[i];
        L2 += moments[i] * moments[i] * omega[i] * omega[i];
    }
    return twoE * moments[rank(moments).middle] / L2;
}

std::string_view to_string(Sweep s) {
    switch (s) {
    case Sweep::moving_mass: return "moving_mass";
    case Sweep::rod_pair: return "rods";
    case Sweep::tip_mass_pair: return "tip_masses";
    case Sweep::energy_ratio: return "energy_ratio";
    }
    return "?";
}

std::string_view to_string(SpinHold h) { return h == SpinHold::omega ? "omega" : "momentum"; }

BodyFamily BodyFamily::moving_mass(const Vec3& base, int axis, double mass, SpinHold hold,
                                   const Vec3& spin) {
    return appendage(Sweep::moving_mass, base, axis, mass, 0.0, hold, spin);
}

BodyFamily BodyFamily::appendage(Sweep shape, const Vec3& base, int axis, double mass,
                                 double hub_radius, SpinHold hold, const Vec3& spin) {
    check_moments(family_fn, base);
    check_axis(family_fn, axis);
    check_nonnegative(family_fn, "mass", mass);
    check_nonnegative(family_fn, "hub radius", hub_radius);
    if (shape == Sweep::energy_ratio)
        throw detail::domain_error(family_fn, "an energy sweep is made by energy_sweep()");
    for (double c : spin)
        if (!std::isfinite(c)) throw detail::domain_error(family_fn, "needs a finite spin; got", c);
    if (spin[0] == 0 && spin[1] == 0 && spin[2] == 0)
        throw detail::domain_error(family_fn, "needs a nonzero spin (omega or momentum)");
    BodyFamily f;
    f.sweep_ = shape;
    f.base_ = base;
    f.axis_ = axis;
    f.mass_ = mass;
    f.hub_ = hub_radius;
    f.hold_ = hold;
    f.spin_ = spin;
    return f;
}

BodyFamily BodyFamily::energy_sweep(const Vec3& moments, double momentum) {
    check_moments(family_fn, moments);
    if (!(momentum > 0) || !std::isfinite(momentum))
        throw detail::domain_error(family_fn, "needs a positive finite |L|; got", momentum);
    BodyFamily f;
    f.sweep_ = Sweep::energy_ratio;
    f.base_ = moments;
    f.momentum_ = momentum;
    return f;
}

std::string_view BodyFamily::parameter_name() const {
    switch (sweep_) {
    case Sweep::moving_mass: return "distance";
    case Sweep::rod_pair:
    case Sweep::tip_mass_pair: return "length";
    case Sweep::energy_ratio: return "energy ratio";
    }
    return "?";
}

Vec3 BodyFamily::moments_at(double p) const {
    switch (sweep_) {
    case Sweep::moving_mass: return with_point_mass(base_, axis_, mass_, p);
    case Sweep::rod_pair: return with_rod_pair(base_, axis_, mass_, hub_, p);
    case Sweep::tip_mass_pair: return with_tip_mass_pair(base_, axis_, mass_, hub_, p);
    case Sweep::energy_ratio: return base_;
    }
    return base_;
}

Vec3 BodyFamily::moments_derivative(double p) const {
    moments_at(p);  // the same checks of p
    switch (sweep_) {
    case Sweep::moving_mass: return add_off_axis({0, 0, 0}, axis_, 2 * mass_ * p);
    case Sweep::rod_pair: return add_off_axis({0, 0, 0}, axis_, 2 * mass_ * (hub_ + 2 * p / 3));
    case Sweep::tip_mass_pair: return add_off_axis({0, 0, 0}, axis_, 4 * mass_ * (hub_ + p));
    case Sweep::energy_ratio: break;
    }
    return {0, 0, 0};
}

FamilyMember BodyFamily::at(double p) const {
    FamilyMember m;
    m.parameter = p;
    m.inertia = moments_at(p);
    if (sweep_ == Sweep::energy_ratio) {
        m.omega0 = omega_for_energy_ratio(base_, p, momentum_);
        return m;
    }
    for (int i = 0; i < 3; ++i)
        m.omega0[i] = hold_ == SpinHold::omega ? spin_[i] : spin_[i] / m.inertia[i];
    return m;
}

}  // namespace quartic::core
