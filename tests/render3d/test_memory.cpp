// SPDX-License-Identifier: BSD-3-Clause
// Rendering many frames in one process must not grow its memory.
#include "sample_scene.hpp"

#include "render3d/renderer.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <string>

namespace {

// VmRSS of this process in kB.
long resident_kb() {
    std::ifstream status("/proc/self/status");
    std::string key;
    long value = -1;
    while (status >> key) {
        if (key == "VmRSS:") {
            status >> value;
            break;
        }
        status.ignore(1 << 12, '\n');
    }
    return value;
}

}  // namespace

TEST_CASE("200 frames leave resident memory within 2 MB of the 20th",
          "[render3d][memory][resident-memory]") {
    using namespace quartic::render3d;
    Scene scene = render3d_test::sample_scene();
    RenderOptions options{800, 600, 4};
    for (int i = 0; i < 20; ++i) render(scene, options);
    long after_20 = resident_kb();
    for (int i = 20; i < 200; ++i) render(scene, options);
    long after_200 = resident_kb();
    INFO("VmRSS after 20 frames " << after_20 << " kB, after 200 " << after_200 << " kB");
    REQUIRE(after_20 > 0);
    REQUIRE(after_200 - after_20 <= 2048);
}
