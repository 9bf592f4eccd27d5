// SPDX-License-Identifier: BSD-3-Clause
#include "render3d/error.hpp"
#include "render3d/tube.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace quartic::render3d;

namespace {

constexpr double pi = std::numbers::pi;

std::vector<Vec3> arc(double radius, double angle, int points) {
    std::vector<Vec3> p;
    for (int i = 0; i < points; ++i) {
        double t = angle * i / (points - 1);
        p.push_back({radius * std::cos(t), radius * std::sin(t), 0});
    }
    return p;
}

}  // namespace

TEST_CASE("transport frames are orthonormal and do not twist on a plane curve",
          "[render3d][tube]") {
    std::vector<PathFrame> frames = transport_frames(arc(2, pi, 40));
    REQUIRE(frames.size() == 40);
    for (const PathFrame& f : frames) {
        REQUIRE(length(f.tangent) == Approx(1).margin(1e-12));
        REQUIRE(length(f.normal) == Approx(1).margin(1e-12));
        REQUIRE(dot(f.tangent, f.normal) == Approx(0).margin(1e-12));
        REQUIRE(length(f.binormal - cross(f.tangent, f.normal)) < 1e-12);
        // Parallel transport along a plane curve keeps the binormal normal to the plane.
        REQUIRE(std::abs(f.binormal.z) == Approx(1).margin(1e-9));
        REQUIRE(f.binormal.z == Approx(frames.front().binormal.z));
    }
}

TEST_CASE("transport frames drop repeated points and refuse a single point", "[render3d][tube]") {
    REQUIRE(transport_frames({{0, 0, 0}, {0, 0, 0}, {1, 0, 0}}).size() == 2);
    REQUIRE_THROWS_WITH(transport_frames({{1, 1, 1}, {1, 1, 1}}),
                        Catch::Contains("two distinct points"));
    REQUIRE_THROWS_AS(tube({{0, 0, 0}, {1, 0, 0}}, -1), Error);
}

TEST_CASE("a straight capped tube is the inscribed prism", "[render3d][tube]") {
    const double r = 0.3;
    const int n = 20;
    Mesh m = tube({{0, 0, 0}, {1, 1, 0}, {2, 2, 0}}, r, n);
    check_mesh(m, "test");
    double area = n / 2.0 * r * r * std::sin(2 * pi / n);
    REQUIRE(enclosed_volume(m) == Approx(area * 2 * std::sqrt(2.0)).epsilon(1e-5));
}

TEST_CASE("a curved tube: outward unit normals, volume by Pappus", "[render3d][tube]") {
    const double bend = 2, r = 0.2;
    std::vector<Vec3> path = arc(bend, pi / 2, 64);
    Mesh m = tube(path, r, 32);
    check_mesh(m, "test");
    // Side vertices: 64 rings of 33; each normal points from the centre line outwards.
    for (std::uint32_t i = 0; i < 64 * 33; ++i) {
        Vec3 centre = path[i / 33];
        REQUIRE(length(m.normal(i)) == Approx(1).margin(1e-6));
        REQUIRE(dot(m.normal(i), m.position(i) - centre) == Approx(r).epsilon(1e-5));
    }
    // Pappus: cross-section area times the centre line's length, up to tessellation.
    REQUIRE(enclosed_volume(m) == Approx(pi * r * r * bend * pi / 2).epsilon(0.01));
    // Without caps the tube is open: fewer triangles.
    REQUIRE(m.closed);
    Mesh open = tube(path, r, 32, false);
    REQUIRE(open.triangle_count() == 63 * 32 * 2);
    REQUIRE_FALSE(open.closed);
}
