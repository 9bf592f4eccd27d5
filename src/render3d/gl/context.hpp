// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// An OSMesa OpenGL 3.3 core context, with its shader programs, vertex buffers and render
// targets. The module's contexts are lent to the threads that render (pool.hpp) and kept
// until the process ends (creating and destroying contexts leaks inside Mesa).
#include "render3d/gl/gl_functions.hpp"
#include "render3d/gl/shaders.hpp"
#include "render3d/module_abi.h"

#include <cstddef>
#include <memory>

namespace quartic::render3d::gl {

class Context {
public:
    // Throws std::runtime_error if OSMesa cannot give a 3.3 core context.
    Context();
    ~Context() = delete;  // kept until the process ends
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    // Makes this context current on this thread (no other thread may have it current
    // then); release() leaves this thread with no context current.
    void make_current();
    static void release();
    const Functions& gl() const { return gl_; }
    // The program for that many lights (0..QR3D_MAX_LIGHTS), compiled on first use.
    const Program& program(int light_count);
    GLint max_samples() const { return max_samples_; }

    // Binds for drawing a samples-times multisampled colour (RGBA8) + depth (24-bit)
    // target covering only region {x, y, width, height} of a width x height image. Its
    // size is rounded up (see bind_targets in context.cpp), so regions that change a
    // little from frame to frame reuse it. Two samples are two single-sampled passes side
    // by side in one target, since llvmpipe multisamples 4x only (docs/design.md §4).
    void bind_targets(int width, int height, int samples, const int32_t region[4]);
    // How many passes the frame is drawn in: 2 for two samples, else 1.
    int passes() const { return passes_; }
    // Places the viewport (and for two passes the scissor) so that pass `pass` draws the
    // region into its part of the target.
    void begin_pass(int pass);
    // Clears the width x height single-sampled target (to the current clear colour),
    // resolves the multisampled region into its place there and binds it for reading.
    // Leaves the viewport, program, vertex array and enables changed: a frame sets them
    // all again.
    void resolve(const int32_t region[4]);

    // Makes the vertex and index buffers (bound to the vertex array) hold at least the
    // given byte counts, growing them geometrically; contents are undefined after growth.
    void reserve_buffers(std::size_t vertex_bytes, std::size_t index_bytes);

private:
    // The single-sampled width x height target, reallocated when its size changes, and
    // the multisampled one of at least w x h a pass, kept while it is not too much larger
    // (context.cpp) and its sample count stays.
    void make_read_target(int width, int height);
    void make_draw_target(int w, int h, int samples, int passes);
    void release_draw_target();
    void release_read_target();
    // Makes resolve_ average that many samples (of passes side by side).
    void use_resolve_program(int samples, bool side_by_side);
    void check_clear_reaches_buffer();
    void bind();  // OSMesaMakeCurrent, under the caller's lock

    OSMesaContext context_ = nullptr;
    unsigned char dummy_buffer_[4 * 4 * 4] = {};  // OSMesa needs one; we draw to FBOs
    Functions gl_;
    Program programs_[QR3D_MAX_LIGHTS + 1];
    ResolveProgram resolve_;
    GLuint resolve_vertex_array_ = 0;
    GLint max_samples_ = 0, max_size_ = 0;
    GLuint vertex_array_ = 0, vertex_buffer_ = 0, index_buffer_ = 0;
    std::size_t vertex_capacity_ = 0, index_capacity_ = 0;
    // draw_color_ is a texture when samples_ > 1, else a renderbuffer.
    GLuint draw_fbo_ = 0, draw_color_ = 0, draw_depth_ = 0, read_fbo_ = 0, read_color_ = 0;
    int draw_width_ = 0, draw_height_ = 0, samples_ = 0;  // the multisampled target, a pass
    int pass_width_ = 0, pass_height_ = 0;                // the part of it a pass draws
    int passes_ = 1;
    int width_ = 0, height_ = 0;       // the single-sampled one
    int region_x_ = 0, region_y_ = 0;  // where the frame's region starts in the image
};

}  // namespace quartic::render3d::gl
