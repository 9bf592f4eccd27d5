// SPDX-License-Identifier: BSD-3-Clause
#include "render3d/gl/draw.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace quartic::render3d::gl {
namespace {

void upload(Context& ctx, const qr3d_frame& f) {
    std::size_t vertex_bytes = 0, index_bytes = 0;
    for (int i = 0; i < f.draw_count; ++i) {
        vertex_bytes += std::size_t(f.draws[i].vertex_count) * 6 * sizeof(float);
        index_bytes += std::size_t(f.draws[i].index_count) * sizeof(std::uint32_t);
    }
    ctx.reserve_buffers(vertex_bytes, index_bytes);
    const Functions& gl = ctx.gl();
    std::size_t vertex_at = 0, index_at = 0;
    for (int i = 0; i < f.draw_count; ++i) {
        const qr3d_draw& d = f.draws[i];
        std::size_t vb = std::size_t(d.vertex_count) * 6 * sizeof(float);
        std::size_t ib = std::size_t(d.index_count) * sizeof(std::uint32_t);
        gl.BufferSubData(GL_ARRAY_BUFFER, GLintptr(vertex_at), GLsizeiptr(vb), d.vertices);
        gl.BufferSubData(GL_ELEMENT_ARRAY_BUFFER, GLintptr(index_at), GLsizeiptr(ib), d.indices);
        vertex_at += vb;
        index_at += ib;
    }
}

void set_frame_uniforms(const Functions& gl, const Program& p, const qr3d_frame& f) {
    gl.UseProgram(p.id);
    gl.UniformMatrix4fv(p.projection, 1, GL_FALSE, f.projection);
    gl.Uniform3fv(p.ambient, 1, f.ambient);
    gl.Uniform1i(p.orthographic, f.orthographic);
    float directions[3 * QR3D_MAX_LIGHTS] = {}, colors[3 * QR3D_MAX_LIGHTS] = {};
    for (int i = 0; i < f.light_count; ++i)
        for (int k = 0; k < 3; ++k) {
            directions[3 * i + k] = f.lights[i].direction[k];
            colors[3 * i + k] = f.lights[i].color[k];
        }
    if (f.light_count > 0) {
        gl.Uniform3fv(p.light_direction, f.light_count, directions);
        gl.Uniform3fv(p.light_color, f.light_count, colors);
    }
}

void set_draw_uniforms(const Functions& gl, const Program& p, const qr3d_draw& d) {
    gl.UniformMatrix4fv(p.model_view, 1, GL_FALSE, d.model_view);
    gl.UniformMatrix3fv(p.normal_matrix, 1, GL_FALSE, d.normal_matrix);
    gl.Uniform4fv(p.color, 1, d.color);
    gl.Uniform1f(p.specular, d.specular);
    gl.Uniform1f(p.shininess, d.shininess);
    gl.FrontFace(d.mirrored ? GL_CW : GL_CCW);
}

// Clears the targets to the background and sets the state every draw starts from.
// Premultiplied throughout, so that blending and the multisample resolve average colours
// correctly over a transparent background. Clearing and resolving the multisampled target
// dominate a simple frame: the target covers only the region the draws can reach
// (Context::bind_targets).
void clear_targets(const Functions& gl, const qr3d_frame& f) {
    const float* bg = f.background;
    gl.ClearColor(bg[0] * bg[3], bg[1] * bg[3], bg[2] * bg[3], bg[3]);
    gl.ClearDepth(1.0);
    gl.DepthMask(GL_TRUE);
    gl.Disable(GL_SCISSOR_TEST);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.Disable(GL_BLEND);
    gl.Disable(GL_CULL_FACE);
    gl.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
}

// Every draw of the frame, in its order, from the meshes uploaded one after the other.
void draw_meshes(const Functions& gl, const Program& program, const qr3d_frame& f) {
    std::size_t base_vertex = 0, index_offset = 0;
    for (int i = 0; i < f.draw_count; ++i) {
        const qr3d_draw& d = f.draws[i];
        set_draw_uniforms(gl, program, d);
        auto draw = [&] {
            gl.DrawElementsBaseVertex(GL_TRIANGLES, GLsizei(d.index_count), GL_UNSIGNED_INT,
                                      reinterpret_cast<const void*>(index_offset),
                                      GLint(base_vertex));
        };
        if (d.translucent) {
            // Back faces, then front faces: right for convex meshes seen through.
            gl.Enable(GL_BLEND);
            gl.DepthMask(GL_FALSE);
            gl.Enable(GL_CULL_FACE);
            gl.CullFace(GL_FRONT);
            draw();
            gl.CullFace(GL_BACK);
            draw();
        } else {
            // Back faces of a closed opaque mesh are hidden: skip rasterizing them.
            if (d.closed)
                gl.Enable(GL_CULL_FACE);
            else
                gl.Disable(GL_CULL_FACE);
            gl.CullFace(GL_BACK);
            draw();
        }
        base_vertex += d.vertex_count;
        index_offset += std::size_t(d.index_count) * sizeof(std::uint32_t);
    }
}

// The projection that samples the image at (x + dx, y + dy) pixels where `projection`
// samples it at (x, y): NDC shifted by -2 dx / width, -2 dy / height, i.e. that much of
// clip w added to clip x and y (row 3 of the column-major matrix).
void shifted_projection(const float projection[16], double dx, double dy, int width, int height,
                        float out[16]) {
    const auto sx = float(-2 * dx / width), sy = float(-2 * dy / height);
    for (int c = 0; c < 4; ++c) {
        const float w = projection[4 * c + 3];
        out[4 * c + 0] = projection[4 * c + 0] + sx * w;
        out[4 * c + 1] = projection[4 * c + 1] + sy * w;
        out[4 * c + 2] = projection[4 * c + 2];
        out[4 * c + 3] = w;
    }
}

// Draws the meshes once per pass of the target. Two passes sample each pixel at the
// offsets of common 2x multisampling, (-1/4, -1/4) and (+1/4, +1/4) from its centre,
// which the resolve then averages.
void draw_passes(Context& ctx, const Program& program, const qr3d_frame& f) {
    const Functions& gl = ctx.gl();
    if (ctx.passes() == 1) {
        draw_meshes(gl, program, f);
        return;
    }
    constexpr double offsets[2] = {-0.25, 0.25};
    for (int pass = 0; pass < ctx.passes(); ++pass) {
        ctx.begin_pass(pass);
        float projection[16];
        shifted_projection(f.projection, offsets[pass], offsets[pass], f.width, f.height,
                           projection);
        gl.UniformMatrix4fv(program.projection, 1, GL_FALSE, projection);
        draw_meshes(gl, program, f);
    }
}

}  // namespace

void draw_frame(Context& ctx, const qr3d_frame& f, std::uint8_t* rgba) {
    const Functions& gl = ctx.gl();
    ctx.bind_targets(f.width, f.height, f.samples, f.region);
    upload(ctx, f);
    const Program& program = ctx.program(f.light_count);
    set_frame_uniforms(gl, program, f);
    clear_targets(gl, f);
    draw_passes(ctx, program, f);

    ctx.resolve(f.region);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadPixels(0, 0, f.width, f.height, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    if (GLenum e = gl.GetError(); e != GL_NO_ERROR) {
        char text[64];
        (void)std::snprintf(text, sizeof text, "OpenGL error 0x%04x while drawing the frame",
                            unsigned(e));
        throw std::runtime_error(text);
    }
}

}  // namespace quartic::render3d::gl
