// SPDX-License-Identifier: BSD-3-Clause
#include "render3d/transform.hpp"

#include "render3d/error.hpp"

#include <numbers>

namespace quartic::render3d {

Mat4 translation(Vec3 offset) {
    Mat4 r;
    r(0, 3) = offset.x;
    r(1, 3) = offset.y;
    r(2, 3) = offset.z;
    return r;
}

// Rodrigues' formula: R = cos a I + sin a [k]x + (1 - cos a) k k^T.
Mat3 rotation3(Vec3 axis, double angle) {
    Vec3 k = normalize(axis);
    if (length(k) == 0) throw Error("render3d::rotation: zero rotation axis");
    double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
    Mat3 r;
    r(0, 0) = c + t * k.x * k.x;
    r(0, 1) = t * k.x * k.y - s * k.z;
    r(0, 2) = t * k.x * k.z + s * k.y;
    r(1, 0) = t * k.y * k.x + s * k.z;
    r(1, 1) = c + t * k.y * k.y;
    r(1, 2) = t * k.y * k.z - s * k.x;
    r(2, 0) = t * k.z * k.x - s * k.y;
    r(2, 1) = t * k.z * k.y + s * k.x;
    r(2, 2) = c + t * k.z * k.z;
    return r;
}

Mat4 rotation(Vec3 axis, double angle) { return affine(rotation3(axis, angle)); }

Mat3 rotation_between(Vec3 from, Vec3 to) {
    Vec3 a = normalize(from), b = normalize(to);
    if (length(a) == 0 || length(b) == 0) throw Error("render3d::rotation_between: zero direction");
    Vec3 axis = cross(a, b);
    double s = length(axis), c = dot(a, b);
    if (s > 1e-12) return rotation3(axis, std::atan2(s, c));
    if (c > 0) return Mat3{};
    // Opposite: any axis perpendicular to a.
    Vec3 helper = std::abs(a.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    return rotation3(cross(a, helper), std::numbers::pi);
}

Mat4 scaling(Vec3 f) {
    Mat4 r;
    r(0, 0) = f.x;
    r(1, 1) = f.y;
    r(2, 2) = f.z;
    return r;
}

Mat4 scaling(double factor) { return scaling(Vec3{factor, factor, factor}); }

Mat4 trs(Vec3 t, const Mat3& rotation, Vec3 s) { return affine(rotation, t) * scaling(s); }

Mat4 affine(const Mat3& linear, Vec3 offset) {
    Mat4 r = translation(offset);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r(i, j) = linear(i, j);
    return r;
}

}  // namespace quartic::render3d
