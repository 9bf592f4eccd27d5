// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The shader programs: Blinn-Phong in eye space, premultiplied output, one variant for
// each number of lights; and the resolves, which average a pixel's samples.
#include "render3d/gl/gl_functions.hpp"

namespace quartic::render3d::gl {

struct Program {
    GLuint id = 0;
    GLint model_view, normal_matrix, projection, color, specular, shininess, ambient,
        light_direction, light_color, orthographic;
};

// Compiles and links; throws std::runtime_error with the GLSL log on failure.
Program build_program(const Functions& gl, int light_count);

// A resolve: a quad over the viewport whose pixel (x, y) is the mean of the samples of
// texel (x, y) - origin of the texture on unit 0. The samples are those of a
// multisampled texture, or those of `samples` single-sampled passes drawn side by side,
// pass i at texel x + i * pass_width.
struct ResolveProgram {
    GLuint id = 0;
    GLint origin = -1, pass_width = -1;
    int samples = 0;  // the count it averages
    bool side_by_side = false;
};

// Compiles and links the resolve for that many samples; throws like build_program.
ResolveProgram build_resolve_program(const Functions& gl, int samples, bool side_by_side);

}  // namespace quartic::render3d::gl
