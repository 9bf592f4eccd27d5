// SPDX-License-Identifier: BSD-3-Clause
#include "render3d/camera.hpp"
#include "render3d/error.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace quartic::render3d;

TEST_CASE("look-at and perspective against a hand computation", "[render3d][camera]") {
    Camera c;
    c.eye = {0, 0, 5};
    c.target = {0, 0, 0};
    c.up = {0, 1, 0};
    c.fov_y_degrees = 90;
    c.z_near = 1;
    c.z_far = 11;
    // Eye space (1, 0.5, -5); cot 45 = 1, aspect 2: ndc (0.5 / 5, 0.5 / 5) = (0.1, 0.1);
    // z_clip = -1.2 (-5) - 2.2 = 3.8, ndc z = 0.76.
    ImagePoint p = project(c, 200, 100, {1, 0.5, 0});
    REQUIRE(p.x == Approx(110));
    REQUIRE(p.y == Approx(45));
    REQUIRE(p.depth == Approx(0.88));
    REQUIRE(p.distance == Approx(5));
    REQUIRE(p.in_front);
    REQUIRE(p.in_view);
    // The target lands in the middle of the image.
    ImagePoint mid = project(c, 200, 100, {0, 0, 0});
    REQUIRE(mid.x == Approx(100));
    REQUIRE(mid.y == Approx(50));
}

TEST_CASE("an oblique look-at: right is +x, up is +z", "[render3d][camera]") {
    Camera c;
    c.eye = {0, -4, 0};
    c.up = {0, 0, 1};
    c.fov_y_degrees = 60;
    // Eye space (1, 1, -4): ndc = sqrt(3) / 4 on both axes.
    ImagePoint p = project(c, 100, 100, {1, 0, 1});
    double ndc = std::sqrt(3.0) / 4;
    REQUIRE(p.x == Approx((1 + ndc) * 50));
    REQUIRE(p.y == Approx((1 - ndc) * 50));
    ImagePoint behind = project(c, 100, 100, {0, -6, 0});
    REQUIRE_FALSE(behind.in_front);
    REQUIRE_FALSE(behind.in_view);
    REQUIRE(behind.distance == Approx(-2));
}

TEST_CASE("orthographic projection", "[render3d][camera]") {
    Camera c;
    c.eye = {0, 0, 10};
    c.projection = Projection::orthographic;
    c.ortho_height = 4;  // 4 x 2 world units on each side of the centre at aspect 2
    ImagePoint p = project(c, 400, 200, {2, 1, 0});
    REQUIRE(p.x == Approx(300));
    REQUIRE(p.y == Approx(50));
    REQUIRE(p.depth == Approx((1 + (20 - 100.1) / 99.9) / 2));
    // Distance along the view does not move a point in an orthographic view.
    ImagePoint q = project(c, 400, 200, {2, 1, -5});
    REQUIRE(q.x == Approx(300));
    REQUIRE(q.depth > p.depth);
}

TEST_CASE("orbit_camera and degenerate cameras", "[render3d][camera]") {
    Camera c = orbit_camera({1, 2, 3}, 10, 90, 0);
    REQUIRE(c.eye.x == Approx(1).margin(1e-12));
    REQUIRE(c.eye.y == Approx(12));
    REQUIRE(c.eye.z == Approx(3));
    Camera bad;
    bad.target = bad.eye;
    REQUIRE_THROWS_WITH(project(bad, 10, 10, {}), Catch::Contains("eye and target coincide"));
    bad = Camera{};
    bad.up = {0, 0, 1};
    REQUIRE_THROWS_WITH(project(bad, 10, 10, {}), Catch::Contains("parallel"));
    bad = Camera{};
    bad.z_near = 0;
    REQUIRE_THROWS_AS(project(bad, 10, 10, {}), Error);
    REQUIRE_THROWS_AS(project(Camera{}, 0, 10, {}), Error);
}
