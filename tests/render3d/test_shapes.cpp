// SPDX-License-Identifier: BSD-3-Clause
#include "render3d/error.hpp"
#include "render3d/shapes.hpp"
#include "render3d/transform.hpp"
#include "render3d/tube.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace quartic::render3d;

namespace {

constexpr double pi = std::numbers::pi;

// Unit normals pointing away from centre, and triangles wound counter-clockwise as
// seen from the side their vertex normals point to.
void require_outward(const Mesh& m, Vec3 centre) {
    check_mesh(m, "test");
    for (std::uint32_t i = 0; i < m.vertices.size(); ++i) {
        CAPTURE(i);
        REQUIRE(length(m.normal(i)) == Approx(1.0).margin(1e-6));
        REQUIRE(dot(m.normal(i), m.position(i) - centre) > 0);
    }
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        std::uint32_t a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
        Vec3 face = cross(m.position(b) - m.position(a), m.position(c) - m.position(a));
        if (length(face) < 1e-12) continue;  // degenerate (none are expected)
        CAPTURE(t);
        for (std::uint32_t v : {a, b, c}) REQUIRE(dot(face, m.normal(v)) > 0);
    }
}

// The area of the regular n-gon inscribed in a circle of radius r.
double polygon_area(double r, int n) { return n / 2.0 * r * r * std::sin(2 * pi / n); }

}  // namespace

TEST_CASE("box: outward unit normals, volume a b c", "[render3d][mesh]") {
    Mesh m = box({2, 3, 0.5});
    REQUIRE(m.vertices.size() == 24);
    REQUIRE(m.triangle_count() == 12);
    require_outward(m, {0, 0, 0});
    REQUIRE(enclosed_volume(m) == Approx(3.0).epsilon(1e-6));
    Bounds b = bounds(m);
    REQUIRE(b.min.x == -1);
    REQUIRE(b.max.y == 1.5);
    REQUIRE_THROWS_AS(box({1, 0, 1}), Error);
}

TEST_CASE("sphere: vertices on the sphere, volume within the tessellation bound",
          "[render3d][mesh]") {
    const double r = 1.5;
    for (auto [segments, rings] : {std::pair{48, 24}, std::pair{12, 6}, std::pair{96, 48}}) {
        CAPTURE(segments, rings);
        Mesh m = sphere(r, segments, rings);
        require_outward(m, {0, 0, 0});
        for (std::uint32_t i = 0; i < m.vertices.size(); ++i)
            REQUIRE(length(m.position(i)) == Approx(r).epsilon(1e-6));
        // Inscribed, so inside the sphere; every face lies within angle alpha of its
        // circumcentre, so the polyhedron holds the ball of radius r cos(alpha).
        double exact = 4.0 / 3.0 * pi * r * r * r;
        double alpha = std::hypot(pi / rings, 2 * pi / segments) / 2;
        double v = enclosed_volume(m);
        REQUIRE(v <= exact);
        REQUIRE(v >= exact * std::pow(std::cos(alpha), 3));
    }
    // The default tessellation is within 1%.
    REQUIRE(enclosed_volume(sphere(1.0)) == Approx(4.0 / 3.0 * pi).epsilon(0.01));
}

TEST_CASE("cylinder: volume of the inscribed prism, close to pi r^2 h", "[render3d][mesh]") {
    const double r = 0.7, h = 2.5;
    for (int n : {3, 8, 48}) {
        CAPTURE(n);
        Mesh m = cylinder(r, h, n);
        require_outward(m, {0, 0, 0});
        REQUIRE(enclosed_volume(m) == Approx(polygon_area(r, n) * h).epsilon(1e-6));
    }
    REQUIRE(enclosed_volume(cylinder(r, h, 48)) == Approx(pi * r * r * h).epsilon(0.003));
    REQUIRE_THROWS_AS(cylinder(1, 1, 2), Error);
}

TEST_CASE("cone: a third of the prism", "[render3d][mesh]") {
    const double r = 0.5, h = 1.2;
    Mesh m = cone(r, h, 32);
    require_outward(m, {0, 0, h / 4});
    REQUIRE(enclosed_volume(m) == Approx(polygon_area(r, 32) * h / 3).epsilon(1e-6));
    Bounds b = bounds(m);
    REQUIRE(b.min.z == 0);
    REQUIRE(b.max.z == Approx(h));
}

TEST_CASE("arrow: shaft plus head from one point to the other", "[render3d][mesh]") {
    Vec3 from{1, 1, 0}, to{1, 1, -2};
    ArrowStyle style{0.05, 0.1, 0.4, 16};
    Mesh m = arrow(from, to, style);
    check_mesh(m, "test");
    double expected = polygon_area(0.05, 16) * 1.6 + polygon_area(0.1, 16) * 0.4 / 3;
    REQUIRE(enclosed_volume(m) == Approx(expected).epsilon(1e-5));
    Bounds b = bounds(m);
    REQUIRE(b.min.z == Approx(-2).margin(1e-6));
    REQUIRE(b.max.z == Approx(0).margin(1e-6));
    for (std::uint32_t i = 0; i < m.vertices.size(); ++i)
        REQUIRE(length(m.normal(i)) == Approx(1.0).margin(1e-6));
    // A head longer than the arrow makes it all head.
    REQUIRE(enclosed_volume(arrow({0, 0, 0}, {0, 0.1, 0}, style)) ==
            Approx(polygon_area(0.1, 16) * 0.1 / 3).epsilon(1e-5));
    REQUIRE_THROWS_AS(arrow(from, from), Error);
}

TEST_CASE("transformed meshes keep outward normals, mirrored ones too", "[render3d][mesh]") {
    Mesh base = box({1, 2, 3});
    Mat4 moved = trs({5, 0, 0}, rotation3({1, 2, 3}, 0.8), {2, 1, 1});
    Mesh m = transformed(base, moved);
    require_outward(m, {5, 0, 0});
    REQUIRE(enclosed_volume(m) == Approx(12.0).epsilon(1e-5));
    Mesh mirrored = transformed(base, scaling(Vec3{-1, 1, 1}));
    require_outward(mirrored, {0, 0, 0});
    REQUIRE(enclosed_volume(mirrored) == Approx(6.0).epsilon(1e-6));
}

TEST_CASE("closed primitives are marked closed, open tubes are not", "[render3d][mesh]") {
    REQUIRE(box({1, 1, 1}).closed);
    REQUIRE(sphere(1).closed);
    REQUIRE(cylinder(1, 1).closed);
    REQUIRE(cone(1, 1).closed);
    REQUIRE(arrow({0, 0, 0}, {1, 0, 0}).closed);
    REQUIRE(transformed(box({1, 1, 1}), scaling(2.0)).closed);
    Mesh m;
    append(m, sphere(1));
    REQUIRE(m.closed);
    append(m, Mesh{});
    REQUIRE(m.closed);
    append(m, tube({{0, 0, 0}, {1, 0, 0}}, 0.1, 8, false));
    REQUIRE_FALSE(m.closed);
}

TEST_CASE("check_mesh names the problem", "[render3d][mesh]") {
    Mesh m = box({1, 1, 1});
    m.indices.push_back(0);
    REQUIRE_THROWS_WITH(check_mesh(m, "here"), Catch::Contains("multiple of 3"));
    m.indices.push_back(0);
    m.indices.push_back(99);
    REQUIRE_THROWS_WITH(check_mesh(m, "here"), Catch::Contains("index 99 out of range"));
    REQUIRE_THROWS_WITH(check_mesh(Mesh{}, "here"), Catch::Contains("here: empty mesh"));
}
