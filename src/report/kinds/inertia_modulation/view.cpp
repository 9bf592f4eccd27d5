// SPDX-License-Identifier: BSD-3-Clause
// kind: inertia_modulation, the 3D view of a row's body (view.hpp).
#include "report/kinds/inertia_modulation/view.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "report/kinds/attitude/spec.hpp"

namespace quartic::report::detail {
namespace {

core::Solid box_solid(std::string name, const core::Vec3& centre, const core::Vec3& size) {
    core::Solid s;
    s.name = std::move(name);
    s.centre = centre;
    s.size = size;
    return s;
}

// A thin cylinder along body axis a (0-based) from distance r0 to r1 on the side `sign`.
core::Solid rod_solid(std::string name, int a, double sign, double r0, double r1, double radius) {
    core::Solid s;
    s.name = std::move(name);
    s.kind = core::SolidKind::cylinder;
    s.axis = a;
    s.radius = radius;
    s.length = r1 - r0;
    s.size = {2 * radius, 2 * radius, 2 * radius};
    s.size[std::size_t(a)] = s.length;
    s.centre[std::size_t(a)] = sign * (r0 + r1) / 2;
    return s;
}

// The farthest the masses reach from the centre over the schedule.
double farthest_reach(const ModulationRow& row) {
    double p = 0;
    for (const core::Deployment& d : row.schedule) p = std::max({p, d.p0, d.p1});
    return row.sweep == core::Sweep::moving_mass ? p : row.hub_radius + p;
}

// The hub's half edge along the masses' axis (view.hpp).
double hub_half_edge(const ModulationRow& row) {
    return row.hub_radius > 0 ? row.hub_radius : farthest_reach(row) / 3;
}

}  // namespace

std::vector<core::Solid> modulation_solids(const ModulationRow& row, double p) {
    const int a = row.axis - 1;
    const core::Vec3& I = row.moments;
    core::Vec3 e{};
    for (int i = 0; i < 3; ++i)
        e[std::size_t(i)] = std::sqrt(std::max(
            0.0, I[std::size_t((i + 1) % 3)] + I[std::size_t((i + 2) % 3)] - I[std::size_t(i)]));
    // Scaled to the half edge along the axis (or, for a plate normal to it, the longest).
    const double h = hub_half_edge(row),
                 along = e[std::size_t(a)] > 0 ? e[std::size_t(a)] : std::max({e[0], e[1], e[2]});
    for (double& x : e) x = std::max(x * 2 * h / along, 0.06 * h);
    std::vector<core::Solid> out{box_solid("bus", {0, 0, 0}, e)};
    const double R = farthest_reach(row), cube = 0.28 * R, thin = 0.03 * R;
    const int sides = row.sweep == core::Sweep::moving_mass ? 1 : 2;
    for (int k = 0; k < sides; ++k) {
        const double sign = k == 0 ? 1 : -1;
        if (row.sweep == core::Sweep::rod_pair) {
            if (p > 0)
                out.push_back(
                    rod_solid("rod", a, sign, row.hub_radius, row.hub_radius + p, 1.6 * thin));
            continue;
        }
        const double r = row.sweep == core::Sweep::moving_mass ? p : row.hub_radius + p;
        if (r > 0) out.push_back(rod_solid("arm", a, sign, 0, r, thin));
        core::Vec3 c{};
        c[std::size_t(a)] = sign * r;
        out.push_back(box_solid("mass", c, {cube, cube, cube}));
    }
    return out;
}

std::shared_ptr<const AttitudeSolution> modulation_view_body(const ModulationRow& row) {
    AttitudeBody b;
    b.label = row.label;
    b.shape = AttitudeShape::box;
    const core::ShapeSchedule s = row.shape();
    b.body.inertia = s.moments(0);
    double p = 0;
    for (const core::Deployment& d : row.schedule) p = std::max({p, d.p0, d.p1});
    b.body.solids = modulation_solids(row, p);
    b.omega0 = row.omega;
    return std::make_shared<const AttitudeSolution>(b);
}

render3d::Camera modulation_camera(const AttitudeSolution& s,
                                   const std::vector<core::Matrix3>& rotations) {
    // Fitted to the instants drawn, as the attitude kind's views are (no trail here).
    return fit_camera(s, view_settings(AttitudeSpec{}), rotations, {});
}

void draw_modulation_view(plot::Axes& ax, const ModulationRow& row, const ModulationRowResult& r,
                          std::size_t i, const plot::Style& style, int samples) {
    const AttitudeSolution& s = *r.view;
    const ViewSettings v = view_settings(AttitudeSpec{}, r.camera);
    const core::Matrix3 R = core::rotation_matrix(r.orientation[i]);
    const std::vector<core::Solid> solids =
        in_view_units(s, modulation_solids(row, row.shape().parameter(r.t[i])));
    draw_view(ax,
              std::make_shared<const render3d::Scene>(attitude_scene(s, solids, R, {}, v, style)),
              view_labels(s, R, v, style), v.aspect, style, samples);
}

}  // namespace quartic::report::detail
