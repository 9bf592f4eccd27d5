// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The shader program: Blinn-Phong in eye space, premultiplied output; one variant for
// each number of lights.
#include "render3d/gl/gl_functions.hpp"

namespace quartic::render3d::gl {

struct Program {
    GLuint id = 0;
    GLint model_view, normal_matrix, projection, color, specular, shininess, ambient,
        light_direction, light_color, orthographic;
};

// Compiles and links; throws std::runtime_error with the GLSL log on failure.
Program build_program(const Functions& gl, int light_count);

}  // namespace quartic::render3d::gl
