// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Scenes shared by the tests and the probe, and a pixel hash.
#include "render3d/image.hpp"
#include "render3d/scene.hpp"

#include <cstdint>

namespace render3d_test {

// Every primitive (box, sphere, cylinder, cone, arrow, tube) plus a translucent sphere,
// on an opaque light background, seen in perspective.
quartic::render3d::Scene sample_scene();

// A figure-like scene: a T-handle of two boxes and three axis arrows, transparent
// background.
quartic::render3d::Scene handle_scene();

// FNV-1a over width, height and the pixel bytes.
std::uint64_t image_hash(const quartic::render3d::Image& image);

}  // namespace render3d_test
