// SPDX-License-Identifier: BSD-3-Clause
#include "render3d/error.hpp"
#include "render3d/linalg.hpp"
#include "render3d/transform.hpp"

#include <catch2/catch.hpp>

#include <numbers>

using namespace quartic::render3d;

namespace {

void require_near(Vec3 a, Vec3 b, double tol = 1e-12) {
    CAPTURE(a.x, a.y, a.z, b.x, b.y, b.z);
    REQUIRE(length(a - b) < tol);
}

}  // namespace

TEST_CASE("rotation3 turns x into y about z by a quarter turn", "[render3d][linalg]") {
    Mat3 r = rotation3({0, 0, 2}, std::numbers::pi / 2);
    require_near(r * Vec3{1, 0, 0}, {0, 1, 0});
    require_near(r * Vec3{0, 1, 0}, {-1, 0, 0});
    require_near(r * Vec3{0, 0, 1}, {0, 0, 1});
    REQUIRE(determinant(r) == Approx(1.0));
    REQUIRE_THROWS_AS(rotation3({0, 0, 0}, 1), Error);
}

TEST_CASE("rotation_between maps one direction onto another", "[render3d][linalg]") {
    Vec3 from{0, 0, 1};
    for (Vec3 to : {Vec3{1, 2, 3}, Vec3{0, 0, 5}, Vec3{0, 0, -1}, Vec3{-1, 0, 0}}) {
        Mat3 r = rotation_between(from, to);
        require_near(r * from, normalize(to), 1e-12);
        REQUIRE(determinant(r) == Approx(1.0));
    }
}

TEST_CASE("trs scales, then rotates, then translates", "[render3d][linalg]") {
    Mat4 m = trs({1, 2, 3}, rotation3({0, 0, 1}, std::numbers::pi / 2), {2, 1, 1});
    require_near(transform_point(m, {1, 0, 0}), {1, 4, 3});
    require_near(transform_point(translation({1, 0, 0}) * scaling(3.0), {1, 1, 1}), {4, 3, 3});
}

TEST_CASE("inverse and normal_matrix", "[render3d][linalg]") {
    Mat4 m = trs({0, 0, 0}, rotation3({1, 1, 0}, 0.7), {2, 3, 0.5});
    Mat3 a = linear_part(m);
    Mat3 id = a * inverse(a);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) REQUIRE(id(i, j) == Approx(i == j ? 1.0 : 0.0).margin(1e-12));
    // A normal stays perpendicular to a transformed tangent.
    Vec3 tangent{1, -1, 0}, normal{1, 1, 0};
    REQUIRE(dot(a * tangent, normal_matrix(m) * normal) == Approx(0).margin(1e-12));
    REQUIRE_THROWS_AS(inverse(linear_part(scaling(Vec3{1, 0, 1}))), Error);
}
