// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Turning a Scene into the module's plain qr3d_frame: validation, eye-space matrices and
// lights, and the draw order.
#include "render3d/module_abi.h"
#include "render3d/scene.hpp"

#include <array>
#include <cstddef>
#include <vector>

namespace quartic::render3d::detail {

// The frame and the draws it points to (which point into the scene's meshes: keep the
// scene alive while the frame is used).
struct FrameData {
    qr3d_frame frame{};
    std::vector<qr3d_draw> draws;
};

// Throws Error naming the offending option, light, material or object.
FrameData build_frame(const Scene& scene, const RenderOptions& options);

// The window rectangle {x, y, width, height} (y up from the bottom row) holding every
// pixel the given objects can cover: their projected bounding boxes with a 2-pixel margin,
// clipped to the image; the whole image when a box reaches behind the near plane.
std::array<int, 4> covered_region(const Scene& scene, const std::vector<std::size_t>& objects,
                                  int width, int height);

// Indices of the objects to draw: opaque ones in scene order, then translucent ones
// (0 < alpha < 1) from the farthest to the nearest (by the eye-space depth of their
// bounding-box centre; ties keep scene order). Fully transparent objects are skipped.
std::vector<std::size_t> draw_order(const Scene& scene);

}  // namespace quartic::render3d::detail
