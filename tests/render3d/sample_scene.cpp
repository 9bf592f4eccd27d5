// SPDX-License-Identifier: BSD-3-Clause
#include "sample_scene.hpp"

#include "render3d/shapes.hpp"
#include "render3d/transform.hpp"
#include "render3d/tube.hpp"

#include <cmath>
#include <numbers>

namespace render3d_test {

using namespace quartic::render3d;

Scene sample_scene() {
    Scene s;
    s.background = {0.95, 0.95, 0.92, 1};
    s.camera = orbit_camera({0, 0, 0.3}, 7, -60, 25);
    s.add(box({1.2, 0.8, 0.5}), translation({-1.2, 0.6, 0.25}), {rgba(0x1f77b4)});
    s.add(sphere(0.5), translation({0.9, 0.9, 0.5}), {rgba(0xd62728)});
    s.add(cylinder(0.3, 1.0), translation({1.2, -1.0, 0.5}), {rgba(0x2ca02c)});
    s.add(cone(0.4, 0.9), translation({-0.4, -1.3, 0}), {rgba(0xff7f0e)});
    s.add(arrow({0, 0, 0}, {0, 0, 1.6}), {}, {rgba(0x222222)});
    std::vector<Vec3> helix;
    for (int i = 0; i <= 120; ++i) {
        double t = i / 120.0 * 4 * std::numbers::pi;
        helix.push_back({0.6 * std::cos(t), 0.6 * std::sin(t), 0.1 + 0.12 * t});
    }
    s.add(tube(helix, 0.05), {}, {rgba(0x9467bd)});
    s.add(sphere(1.0), translation({0, 0, 0.8}), {rgba(0x17becf, 0.3)});
    return s;
}

Scene handle_scene() {
    Scene s;
    s.camera = orbit_camera({0, 0, 0}, 6, 30, 20);
    s.add(box({2.0, 0.3, 0.3}), {}, {rgba(0x8c564b)});
    s.add(box({0.3, 0.3, 1.4}), translation({0, 0, -0.85}), {rgba(0x8c564b)});
    s.add(arrow({0, 0, 0}, {1.6, 0, 0}), {}, {rgba(0xd62728)});
    s.add(arrow({0, 0, 0}, {0, 1.6, 0}), {}, {rgba(0x2ca02c)});
    s.add(arrow({0, 0, 0}, {0, 0, 1.6}), {}, {rgba(0x1f77b4)});
    return s;
}

std::uint64_t image_hash(const Image& image) {
    std::uint64_t h = 1469598103934665603ull;
    auto mix = [&](std::uint8_t byte) { h = (h ^ byte) * 1099511628211ull; };
    for (int v : {image.width, image.height})
        for (int k = 0; k < 4; ++k) mix(std::uint8_t(v >> (8 * k)));
    for (std::uint8_t b : image.rgba) mix(b);
    return h;
}

}  // namespace render3d_test
