// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A tube of constant radius along a 3D polyline, framed by parallel transport so the
// rings do not twist needlessly along the path.
#include "render3d/mesh.hpp"

#include <vector>

namespace quartic::render3d {

// An orthonormal frame at one path point: tangent, normal and binormal = tangent x normal.
struct PathFrame {
    Vec3 point, tangent, normal, binormal;
};

// Parallel-transport frames along path (consecutive duplicate points are dropped). The
// tangent at an interior point bisects its two segments; each normal is the previous
// one rotated by the rotation taking the previous tangent to this one. Throws Error for
// fewer than two distinct points or non-finite ones.
std::vector<PathFrame> transport_frames(const std::vector<Vec3>& path);

// `segments` (>= 3) vertices a ring, one ring a path point; caps closes both ends with
// flat discs (then enclosed_volume applies).
Mesh tube(const std::vector<Vec3>& path, double radius, int segments = 24, bool caps = true);

}  // namespace quartic::render3d
