// SPDX-License-Identifier: BSD-3-Clause
#include "core/shapes.hpp"

#include <cmath>
#include <string>

#include "core/detail/messages.hpp"

namespace quartic::core {

std::string_view to_string(SolidKind k) { return k == SolidKind::cylinder ? "cylinder" : "box"; }

bool ShapeBody::symmetric_top() const {
    return inertia[0] == inertia[1] || inertia[1] == inertia[2] || inertia[0] == inertia[2];
}

namespace {

// Throws DomainError naming `what` unless value is positive and finite.
void require_positive(std::string_view fn, std::string_view what, double value) {
    if (!(value > 0) || !std::isfinite(value))
        throw detail::domain_error(fn, std::string(what) + " must be positive and finite; got",
                                   value);
}

// Box of mass m, edges (a, b, c): m(b² + c²)/12, m(c² + a²)/12, m(a² + b²)/12
// (L&L §32, problem 2).
Vec3 box_moments(double m, const Vec3& e) {
    const double a2 = e[0] * e[0], b2 = e[1] * e[1], c2 = e[2] * e[2];
    return {m * (b2 + c2) / 12, m * (c2 + a2) / 12, m * (a2 + b2) / 12};
}

// Cylinder of mass m, radius r, length ℓ along `axis`: m r²/2 about the axis,
// m(3r² + ℓ²)/12 about a diameter through the centre (L&L §32, problem 2).
Vec3 cylinder_moments(double m, double r, double l, int axis) {
    const double transverse = m * (3 * r * r + l * l) / 12;
    Vec3 out{transverse, transverse, transverse};
    out[axis] = m * r * r / 2;
    return out;
}

Solid box_solid(std::string name, double mass, const Vec3& size, const Vec3& centre) {
    Solid s;
    s.name = std::move(name);
    s.kind = SolidKind::box;
    s.mass = mass;
    s.size = size;
    s.centre = centre;
    return s;
}

Solid cylinder_solid(std::string name, const CylinderSpec& c, int axis, const Vec3& centre) {
    Solid s;
    s.name = std::move(name);
    s.kind = SolidKind::cylinder;
    s.mass = c.mass;
    s.radius = c.radius;
    s.length = c.length;
    s.axis = axis;
    s.size = {2 * c.radius, 2 * c.radius, 2 * c.radius};
    s.size[axis] = c.length;
    s.centre = centre;
    return s;
}

// The solids moved so that their combined centre of mass is the origin, and the moments
// about it: Σ [I_s + m_s (|d|² - d_k²)] along each axis k (parallel axes, L&L §32). The
// off-diagonal terms -m_s d_j d_k vanish because every centre lies on one body axis and
// the solids are aligned with the axes (asserted by the callers' placements).
ShapeBody assemble(std::vector<Solid> solids) {
    ShapeBody body;
    Vec3 moment{};
    for (const Solid& s : solids) {
        body.mass += s.mass;
        for (int k = 0; k < 3; ++k) moment[k] += s.mass * s.centre[k];
    }
    for (Solid& s : solids)
        for (int k = 0; k < 3; ++k) s.centre[k] -= moment[k] / body.mass;
    for (const Solid& s : solids) {
        const Vec3 own = solid_moments(s);
        const Vec3& d = s.centre;
        const double d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        for (int k = 0; k < 3; ++k) body.inertia[k] += own[k] + s.mass * (d2 - d[k] * d[k]);
    }
    body.solids = std::move(solids);
    return body;
}

}  // namespace

Vec3 solid_moments(const Solid& s) {
    if (s.kind == SolidKind::cylinder) return cylinder_moments(s.mass, s.radius, s.length, s.axis);
    return box_moments(s.mass, s.size);
}

ShapeBody box_body(double mass, double a, double b, double c) {
    constexpr std::string_view fn = "quartic::core::box_body";
    require_positive(fn, "the mass", mass);
    require_positive(fn, "the edge a (along x)", a);
    require_positive(fn, "the edge b (along y)", b);
    require_positive(fn, "the edge c (along z)", c);
    return assemble({box_solid("box", mass, {a, b, c}, {0, 0, 0})});
}

ShapeBody t_handle(const CylinderSpec& handle, const CylinderSpec& shaft) {
    constexpr std::string_view fn = "quartic::core::t_handle";
    require_positive(fn, "the handle mass", handle.mass);
    require_positive(fn, "the handle radius", handle.radius);
    require_positive(fn, "the handle length", handle.length);
    require_positive(fn, "the shaft mass", shaft.mass);
    require_positive(fn, "the shaft radius", shaft.radius);
    require_positive(fn, "the shaft length", shaft.length);
    if (2 * shaft.radius > handle.length)
        throw detail::domain_error(fn, "the shaft diameter", 2 * shaft.radius,
                                   "must not exceed the handle length", handle.length);
    // Handle axis on x through the origin; the shaft from z = r_h to z = r_h + ℓ_s.
    return assemble({cylinder_solid("handle", handle, 0, {0, 0, 0}),
                     cylinder_solid("shaft", shaft, 2, {0, 0, handle.radius + shaft.length / 2})});
}

ShapeBody spacecraft_body(const BoxSpec& bus, const PanelSpec& panels) {
    constexpr std::string_view fn = "quartic::core::spacecraft_body";
    require_positive(fn, "the bus mass", bus.mass);
    require_positive(fn, "the bus edge along x", bus.size[0]);
    require_positive(fn, "the bus edge along y", bus.size[1]);
    require_positive(fn, "the bus edge along z", bus.size[2]);
    require_positive(fn, "the panel mass", panels.mass);
    require_positive(fn, "the panel width", panels.width);
    require_positive(fn, "the panel length", panels.length);
    require_positive(fn, "the panel thickness", panels.thickness);
    require_positive(fn, "the panel offset", panels.offset);
    const int k = panels.axis;
    if (k < 0 || k > 2)
        throw detail::domain_error(fn, "the panel axis must be 0 (x), 1 (y) or 2 (z); got",
                                   double(k));
    const double clear = (bus.size[k] + panels.length) / 2;
    if (panels.offset < clear)
        throw detail::domain_error(fn, "the panel offset", panels.offset,
                                   "puts the panels inside the bus: it must be at least (bus "
                                   "edge + panel length)/2 =",
                                   clear);
    Vec3 size{};
    size[k] = panels.length;
    size[(k + 2) % 3] = panels.width;
    size[(k + 1) % 3] = panels.thickness;
    Vec3 minus{}, plus{};
    minus[k] = -panels.offset;
    plus[k] = panels.offset;
    const std::string axis_name(1, "xyz"[k]);
    return assemble({box_solid("bus", bus.mass, bus.size, {0, 0, 0}),
                     box_solid("panel -" + axis_name, panels.mass, size, minus),
                     box_solid("panel +" + axis_name, panels.mass, size, plus)});
}

}  // namespace quartic::core
