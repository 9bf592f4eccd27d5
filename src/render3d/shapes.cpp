// SPDX-License-Identifier: BSD-3-Clause
#include "render3d/shapes.hpp"

#include "render3d/error.hpp"
#include "render3d/transform.hpp"

#include <cmath>
#include <numbers>
#include <string>

namespace quartic::render3d {
namespace {

constexpr double two_pi = 2 * std::numbers::pi;

void require(bool ok, const char* caller, const std::string& what) {
    if (!ok) throw Error(std::string(caller) + ": " + what);
}

void require_length(double v, const char* caller, const char* name) {
    require(std::isfinite(v) && v > 0, caller,
            std::string(name) + " " + std::to_string(v) + " must be finite and > 0");
}

void require_count(int n, int least, const char* caller, const char* name) {
    require(n >= least && n <= 4096, caller,
            std::string(name) + " " + std::to_string(n) + " is not in " + std::to_string(least) +
                "..4096");
}

// One face of a box: normal n, in-plane axes u, v with u x v = n.
void add_box_face(Mesh& m, Vec3 half, Vec3 n, Vec3 u, Vec3 v) {
    auto scaled = [&](Vec3 p) { return Vec3{p.x * half.x, p.y * half.y, p.z * half.z}; };
    std::uint32_t a = m.add_vertex(scaled(n - u - v), n);
    std::uint32_t b = m.add_vertex(scaled(n + u - v), n);
    std::uint32_t c = m.add_vertex(scaled(n + u + v), n);
    std::uint32_t d = m.add_vertex(scaled(n - u + v), n);
    m.add_triangle(a, b, c);
    m.add_triangle(a, c, d);
}

// A flat disc of n triangles in the plane z = z0 facing +z (up) or -z.
void add_disc(Mesh& m, double radius, double z0, int n, bool up) {
    Vec3 normal{0, 0, up ? 1.0 : -1.0};
    std::uint32_t centre = m.add_vertex({0, 0, z0}, normal);
    std::uint32_t first = std::uint32_t(m.vertices.size());
    for (int j = 0; j < n; ++j) {
        double phi = two_pi * j / n;
        m.add_vertex({radius * std::cos(phi), radius * std::sin(phi), z0}, normal);
    }
    for (int j = 0; j < n; ++j) {
        std::uint32_t a = first + j, b = first + (j + 1) % n;
        if (up)
            m.add_triangle(centre, a, b);
        else
            m.add_triangle(centre, b, a);
    }
}

}  // namespace

Mesh box(Vec3 size) {
    require_length(size.x, "render3d::box", "size.x");
    require_length(size.y, "render3d::box", "size.y");
    require_length(size.z, "render3d::box", "size.z");
    Vec3 half = size * 0.5;
    const Vec3 x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
    Mesh m;
    add_box_face(m, half, x, y, z);
    add_box_face(m, half, -x, z, y);
    add_box_face(m, half, y, z, x);
    add_box_face(m, half, -y, x, z);
    add_box_face(m, half, z, x, y);
    add_box_face(m, half, -z, y, x);
    m.closed = true;
    return m;
}

// Vertex (i, j) at polar angle pi i / rings and azimuth 2 pi j / segments; the seam
// column j = segments repeats j = 0. Triangles touching a pole collapse to one each.
Mesh sphere(double radius, int segments, int rings) {
    require_length(radius, "render3d::sphere", "radius");
    require_count(segments, 3, "render3d::sphere", "segments");
    require_count(rings, 2, "render3d::sphere", "rings");
    Mesh m;
    for (int i = 0; i <= rings; ++i) {
        double theta = std::numbers::pi * i / rings;
        for (int j = 0; j <= segments; ++j) {
            double phi = two_pi * j / segments;
            Vec3 n{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                   std::cos(theta)};
            if (i == 0 || i == rings) n = {0, 0, i == 0 ? 1.0 : -1.0};  // exact poles
            m.add_vertex(n * radius, n);
        }
    }
    auto at = [&](int i, int j) { return std::uint32_t(i * (segments + 1) + j); };
    for (int i = 0; i < rings; ++i)
        for (int j = 0; j < segments; ++j) {
            // Going south (i + 1) then east (j + 1) winds counter-clockwise outside.
            if (i != rings - 1) m.add_triangle(at(i, j), at(i + 1, j), at(i + 1, j + 1));
            if (i != 0) m.add_triangle(at(i, j), at(i + 1, j + 1), at(i, j + 1));
        }
    m.closed = true;
    return m;
}

Mesh cylinder(double radius, double height, int segments) {
    require_length(radius, "render3d::cylinder", "radius");
    require_length(height, "render3d::cylinder", "height");
    require_count(segments, 3, "render3d::cylinder", "segments");
    Mesh m;
    double z0 = -height / 2, z1 = height / 2;
    for (int j = 0; j <= segments; ++j) {
        double phi = two_pi * j / segments;
        Vec3 n{std::cos(phi), std::sin(phi), 0};
        m.add_vertex({radius * n.x, radius * n.y, z0}, n);
        m.add_vertex({radius * n.x, radius * n.y, z1}, n);
    }
    for (int j = 0; j < segments; ++j) {
        std::uint32_t b0 = 2 * j, t0 = b0 + 1, b1 = b0 + 2, t1 = b0 + 3;
        m.add_triangle(b0, b1, t1);
        m.add_triangle(b0, t1, t0);
    }
    add_disc(m, radius, z0, segments, false);
    add_disc(m, radius, z1, segments, true);
    m.closed = true;
    return m;
}

// The side normal of a cone of slope radius/height at azimuth phi is
// (height cos phi, height sin phi, radius), normalized; each side triangle has its own
// apex vertex with the normal of its mid azimuth.
Mesh cone(double radius, double height, int segments) {
    require_length(radius, "render3d::cone", "radius");
    require_length(height, "render3d::cone", "height");
    require_count(segments, 3, "render3d::cone", "segments");
    Mesh m;
    auto side_normal = [&](double phi) {
        return Vec3{height * std::cos(phi), height * std::sin(phi), radius};
    };
    for (int j = 0; j < segments; ++j) {
        double p0 = two_pi * j / segments, p1 = two_pi * (j + 1) / segments;
        std::uint32_t a =
            m.add_vertex({radius * std::cos(p0), radius * std::sin(p0), 0}, side_normal(p0));
        std::uint32_t b =
            m.add_vertex({radius * std::cos(p1), radius * std::sin(p1), 0}, side_normal(p1));
        std::uint32_t apex = m.add_vertex({0, 0, height}, side_normal((p0 + p1) / 2));
        m.add_triangle(a, b, apex);
    }
    add_disc(m, radius, 0, segments, false);
    m.closed = true;
    return m;
}

Mesh arrow(Vec3 from, Vec3 to, const ArrowStyle& style) {
    const char* caller = "render3d::arrow";
    require(is_finite(from) && is_finite(to), caller, "non-finite end point");
    double len = length(to - from);
    require(len > 0, caller, "zero-length arrow");
    require_length(style.shaft_radius, caller, "shaft_radius");
    require_length(style.head_radius, caller, "head_radius");
    require_length(style.head_length, caller, "head_length");
    double head = std::min(style.head_length, len);
    Mesh m = cone(style.head_radius, head, style.segments);
    m = transformed(m, translation({0, 0, len - head}));
    if (len - head > 0) {
        double shaft = len - head;
        append(m, transformed(cylinder(style.shaft_radius, shaft, style.segments),
                              translation({0, 0, shaft / 2})));
    }
    return transformed(m, affine(rotation_between({0, 0, 1}, to - from), from));
}

}  // namespace quartic::render3d
