// SPDX-License-Identifier: BSD-3-Clause
#include "render3d/tube.hpp"

#include "render3d/error.hpp"
#include "render3d/transform.hpp"

#include <cmath>
#include <numbers>
#include <string>

namespace quartic::render3d {
namespace {

// Any unit vector perpendicular to the unit vector t.
Vec3 perpendicular(Vec3 t) {
    Vec3 helper = std::abs(t.x) < 0.6 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    return normalize(cross(t, cross(helper, t)));
}

}  // namespace

std::vector<PathFrame> transport_frames(const std::vector<Vec3>& path) {
    std::vector<Vec3> points;
    for (Vec3 p : path) {
        if (!is_finite(p)) throw Error("render3d::tube: non-finite path point");
        if (points.empty() || length(p - points.back()) > 1e-12) points.push_back(p);
    }
    if (points.size() < 2)
        throw Error("render3d::tube: the path needs two distinct points, got " +
                    std::to_string(points.size()));
    std::size_t n = points.size();
    std::vector<PathFrame> frames(n);
    for (std::size_t i = 0; i < n; ++i) {
        Vec3 in = i > 0 ? normalize(points[i] - points[i - 1]) : Vec3{};
        Vec3 out = i + 1 < n ? normalize(points[i + 1] - points[i]) : Vec3{};
        Vec3 t = normalize(in + out);
        if (length(t) == 0) t = out;  // a full reversal: follow the new direction
        frames[i].point = points[i];
        frames[i].tangent = t;
    }
    frames[0].normal = perpendicular(frames[0].tangent);
    for (std::size_t i = 1; i < n; ++i) {
        Vec3 carried =
            rotation_between(frames[i - 1].tangent, frames[i].tangent) * frames[i - 1].normal;
        // Remove the drift so the frame stays orthonormal.
        Vec3 t = frames[i].tangent;
        frames[i].normal = normalize(carried - t * dot(carried, t));
    }
    for (PathFrame& f : frames) f.binormal = cross(f.tangent, f.normal);
    return frames;
}

// Ring vertex j of frame f sits at point + radius (cos phi normal + sin phi binormal);
// going east (j + 1) then forward (next ring) winds counter-clockwise outside, since
// binormal x tangent = normal.
Mesh tube(const std::vector<Vec3>& path, double radius, int segments, bool caps) {
    if (!(std::isfinite(radius) && radius > 0))
        throw Error("render3d::tube: radius " + std::to_string(radius) + " must be finite and > 0");
    if (segments < 3 || segments > 4096)
        throw Error("render3d::tube: segments " + std::to_string(segments) + " is not in 3..4096");
    std::vector<PathFrame> frames = transport_frames(path);
    const double two_pi = 2 * std::numbers::pi;
    Mesh m;
    auto ring_offset = [&](const PathFrame& f, int j) {
        double phi = two_pi * j / segments;
        return f.normal * std::cos(phi) + f.binormal * std::sin(phi);
    };
    for (const PathFrame& f : frames)
        for (int j = 0; j <= segments; ++j) {
            Vec3 r = ring_offset(f, j);
            m.add_vertex(f.point + r * radius, r);
        }
    auto at = [&](std::size_t i, int j) { return std::uint32_t(i * (segments + 1) + j); };
    for (std::size_t i = 0; i + 1 < frames.size(); ++i)
        for (int j = 0; j < segments; ++j) {
            m.add_triangle(at(i, j), at(i, j + 1), at(i + 1, j + 1));
            m.add_triangle(at(i, j), at(i + 1, j + 1), at(i + 1, j));
        }
    if (caps)
        for (bool end : {false, true}) {
            const PathFrame& f = end ? frames.back() : frames.front();
            Vec3 n = end ? f.tangent : -f.tangent;
            std::uint32_t centre = m.add_vertex(f.point, n);
            std::uint32_t first = std::uint32_t(m.vertices.size());
            for (int j = 0; j < segments; ++j)
                m.add_vertex(f.point + ring_offset(f, j) * radius, n);
            for (int j = 0; j < segments; ++j) {
                std::uint32_t a = first + j, b = first + (j + 1) % segments;
                if (end)
                    m.add_triangle(centre, a, b);
                else
                    m.add_triangle(centre, b, a);
            }
        }
    m.closed = caps;
    return m;
}

}  // namespace quartic::render3d
