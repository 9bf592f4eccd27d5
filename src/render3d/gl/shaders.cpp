// SPDX-License-Identifier: BSD-3-Clause
#include "render3d/gl/shaders.hpp"

#include <stdexcept>
#include <string>

namespace quartic::render3d::gl {
namespace {

const char* vertex_source = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_model_view;
uniform mat3 u_normal_matrix;
uniform mat4 u_projection;
out vec3 v_position;
out vec3 v_normal;
void main() {
    vec4 p = u_model_view * vec4(a_position, 1.0);
    v_position = p.xyz;
    v_normal = u_normal_matrix * a_normal;
    gl_Position = u_projection * p;
}
)";

// Two-sided: a back face (seen inside an open tube) is lit with its normal flipped.
// LIGHT_COUNT is a compile-time constant: llvmpipe runs a loop of uniform length
// several times slower than an unrolled one.
const char* fragment_source = R"(
in vec3 v_position;
in vec3 v_normal;
uniform vec4 u_color;
uniform float u_specular;
uniform float u_shininess;
uniform vec3 u_ambient;
uniform vec3 u_light_direction[LIGHT_COUNT + 1];
uniform vec3 u_light_color[LIGHT_COUNT + 1];
uniform bool u_orthographic;
out vec4 frag_color;
void main() {
    vec3 n = normalize(gl_FrontFacing ? v_normal : -v_normal);
    vec3 v = u_orthographic ? vec3(0.0, 0.0, 1.0) : normalize(-v_position);
    vec3 c = u_ambient * u_color.rgb;
    for (int i = 0; i < LIGHT_COUNT; ++i) {
        vec3 l = u_light_direction[i];
        float diffuse = max(dot(n, l), 0.0);
        float highlight = diffuse > 0.0
            ? pow(max(dot(n, normalize(l + v)), 0.0), u_shininess) : 0.0;
        c += u_light_color[i] * (diffuse * u_color.rgb + vec3(highlight * u_specular));
    }
    frag_color = vec4(min(c, vec3(1.0)) * u_color.a, u_color.a);
}
)";

// The resolve draws a quad over the viewport (a strip of four vertices made from
// gl_VertexID, no buffers) and averages the samples as Mesa's own resolve blit does:
// 0 + s0 + s1 + ... in sample order, times 1 / SAMPLES, so its pixels are the blit's.
// Unlike the blit's shader, which llvmpipe compiles anew in every process, this one is
// GLSL and so comes from Mesa's shader cache after the first run (docs/design.md §4).
// SIDE_BY_SIDE averages single-sampled passes drawn side by side instead (two samples:
// llvmpipe multisamples 4x only).
const char* resolve_vertex_source = R"(#version 330 core
void main() {
    vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1));
    gl_Position = vec4(2.0 * corner - 1.0, 0.0, 1.0);
}
)";

const char* resolve_fragment_source = R"(
#ifdef SIDE_BY_SIDE
uniform sampler2D u_samples;
uniform int u_pass_width;
#define SAMPLE(i) texelFetch(u_samples, texel + ivec2((i) * u_pass_width, 0), 0)
#else
uniform sampler2DMS u_samples;
#define SAMPLE(i) texelFetch(u_samples, texel, (i))
#endif
uniform ivec2 u_origin;
out vec4 frag_color;
void main() {
    ivec2 texel = ivec2(gl_FragCoord.xy) - u_origin;
    vec4 sum = vec4(0.0);
    for (int i = 0; i < SAMPLES; ++i) sum += SAMPLE(i);
    frag_color = sum * (1.0 / float(SAMPLES));
}
)";

GLuint compile(const Functions& gl, GLenum kind, const std::string& source) {
    GLuint shader = gl.CreateShader(kind);
    const char* text = source.c_str();
    gl.ShaderSource(shader, 1, &text, nullptr);
    gl.CompileShader(shader);
    GLint ok = 0;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048] = "";
        gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
        gl.DeleteShader(shader);
        throw std::runtime_error(std::string("shader compilation failed: ") + log);
    }
    return shader;
}

// The linked program of the two sources; deletes the shaders.
GLuint link(const Functions& gl, const std::string& vertex, const std::string& fragment) {
    GLuint vs = compile(gl, GL_VERTEX_SHADER, vertex);
    GLuint fs = compile(gl, GL_FRAGMENT_SHADER, fragment);
    GLuint id = gl.CreateProgram();
    gl.AttachShader(id, vs);
    gl.AttachShader(id, fs);
    gl.LinkProgram(id);
    gl.DeleteShader(vs);
    gl.DeleteShader(fs);
    GLint ok = 0;
    gl.GetProgramiv(id, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[2048] = "";
        gl.GetProgramInfoLog(id, sizeof log, nullptr, log);
        gl.DeleteProgram(id);
        throw std::runtime_error(std::string("shader link failed: ") + log);
    }
    return id;
}

}  // namespace

Program build_program(const Functions& gl, int light_count) {
    // The +1 keeps the arrays non-empty when there are no lights.
    std::string header = "#version 330 core\n#define LIGHT_COUNT " + std::to_string(light_count);
    Program p;
    p.id = link(gl, vertex_source, header + fragment_source);
    auto at = [&](const char* name) { return gl.GetUniformLocation(p.id, name); };
    p.model_view = at("u_model_view");
    p.normal_matrix = at("u_normal_matrix");
    p.projection = at("u_projection");
    p.color = at("u_color");
    p.specular = at("u_specular");
    p.shininess = at("u_shininess");
    p.ambient = at("u_ambient");
    p.light_direction = at("u_light_direction");
    p.light_color = at("u_light_color");
    p.orthographic = at("u_orthographic");
    return p;
}

ResolveProgram build_resolve_program(const Functions& gl, int samples, bool side_by_side) {
    std::string header = "#version 330 core\n#define SAMPLES " + std::to_string(samples) +
                         (side_by_side ? "\n#define SIDE_BY_SIDE 1\n" : "\n");
    ResolveProgram p;
    p.id = link(gl, resolve_vertex_source, header + resolve_fragment_source);
    p.origin = gl.GetUniformLocation(p.id, "u_origin");
    p.pass_width = gl.GetUniformLocation(p.id, "u_pass_width");
    p.samples = samples;
    p.side_by_side = side_by_side;
    return p;
}

}  // namespace quartic::render3d::gl
