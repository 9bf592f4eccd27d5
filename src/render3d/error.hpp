// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The exception types of the 3D layer.
#include <stdexcept>

namespace quartic::render3d {

// Thrown for a bad scene (empty mesh, non-finite transform, degenerate camera, an
// unusable image size) and for any failure of the OpenGL back end. The message names
// the function and the offending value, e.g. "render3d::render: width 0 is not in 1..16384".
class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The GL module (quartic_render3d_gl) could not be found or loaded; the message lists
// every path tried. A caller may catch this one to draw a 2D fallback.
class ModuleError : public Error {
public:
    using Error::Error;
};

}  // namespace quartic::render3d
