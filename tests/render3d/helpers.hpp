// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Test helpers: running a command in a child process, counting ink.
#include "render3d/image.hpp"

#include <cstdio>
#include <string>
#include <sys/wait.h>

#include "command.hpp"

namespace render3d_test {

using quartic::test::CommandResult;  // tests/support/command.hpp
using quartic::test::run_command;

// The alpha-weighted centroid of the ink (alpha > 0) in image coordinates: x right, y down
// from the top-left corner, pixel (i, j) centred at (i + 0.5, j + 0.5).
struct Centroid {
    double x = 0, y = 0, weight = 0;
};

inline Centroid ink_centroid(const quartic::render3d::Image& image) {
    Centroid c;
    for (int j = 0; j < image.height; ++j)
        for (int i = 0; i < image.width; ++i) {
            double a = image.pixel(i, j)[3];
            c.x += a * (i + 0.5);
            c.y += a * (j + 0.5);
            c.weight += a;
        }
    if (c.weight > 0) {
        c.x /= c.weight;
        c.y /= c.weight;
    }
    return c;
}

}  // namespace render3d_test
