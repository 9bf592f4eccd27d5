// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Affine transforms as 4x4 matrices: compose with *, the rightmost applies first,
// e.g. translation(t) * rotation(axis, a) * scaling(s) scales, then rotates, then moves.
#include "render3d/linalg.hpp"

namespace quartic::render3d {

Mat4 translation(Vec3 offset);
// Right-handed rotation by angle (radians) about axis (any non-zero length).
Mat3 rotation3(Vec3 axis, double angle);
Mat4 rotation(Vec3 axis, double angle);
// The shortest rotation taking the direction from onto the direction to (both non-zero);
// a half turn about an axis perpendicular to from when they are opposite.
Mat3 rotation_between(Vec3 from, Vec3 to);
Mat4 scaling(Vec3 factors);
Mat4 scaling(double factor);
// translation(t) * rotation * scaling(s), the usual way to place a mesh.
Mat4 trs(Vec3 t, const Mat3& rotation, Vec3 s = {1, 1, 1});
// A 3x3 linear map as a 4x4 transform.
Mat4 affine(const Mat3& linear, Vec3 offset = {});

}  // namespace quartic::render3d
