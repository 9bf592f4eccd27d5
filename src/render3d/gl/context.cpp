// SPDX-License-Identifier: BSD-3-Clause
#include "render3d/gl/context.hpp"

#include <algorithm>
#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <string>

namespace quartic::render3d::gl {
namespace {

// Mesa crashes in context creation on an unknown GALLIUM_DRIVER, and softpipe cannot
// multisample; the program sanitizes the environment at start (render3d/environment.hpp),
// but refuse here too in case it was changed since.
void check_gallium_driver() {
    // Read only: the environment is settled before any thread starts.
    const char* value = std::getenv("GALLIUM_DRIVER");  // NOLINT(concurrency-mt-unsafe)
    if (value != nullptr && std::string(value) != "llvmpipe")
        throw std::runtime_error(std::string("GALLIUM_DRIVER=") + value +
                                 " is not llvmpipe; refusing to create a context");
}

OSMesaContext create_core_context() {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_STENCIL_BITS,
                              0,
                              OSMESA_ACCUM_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    OSMesaContext c = ::OSMesaCreateContextAttribs(attributes, nullptr);
    if (c == nullptr)
        throw std::runtime_error(
            "OSMesaCreateContextAttribs failed to give an OpenGL 3.3 "
            "core context");
    return c;
}

// Held while a context is made current: see check_clear_reaches_buffer.
std::mutex& binding_mutex() {
    static std::mutex m;
    return m;
}

}  // namespace

Context::Context() {
    check_gallium_driver();
    context_ = create_core_context();
    try {
        make_current();
        gl_ = load_functions();
        GLint major = 0, minor = 0;
        gl_.GetIntegerv(GL_MAJOR_VERSION, &major);
        gl_.GetIntegerv(GL_MINOR_VERSION, &minor);
        if (major * 10 + minor < 33)
            throw std::runtime_error("OpenGL " + std::to_string(major) + "." +
                                     std::to_string(minor) + " is below 3.3");
        check_clear_reaches_buffer();
        gl_.GetIntegerv(GL_MAX_SAMPLES, &max_samples_);
        gl_.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size_);
        gl_.GenVertexArrays(1, &resolve_vertex_array_);  // no attributes
        gl_.GenVertexArrays(1, &vertex_array_);
        gl_.GenBuffers(1, &vertex_buffer_);
        gl_.GenBuffers(1, &index_buffer_);
        gl_.BindVertexArray(vertex_array_);
        gl_.BindBuffer(GL_ARRAY_BUFFER, vertex_buffer_);
        gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer_);  // recorded in the VAO
        const GLsizei stride = 6 * sizeof(float);
        gl_.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
        gl_.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                                reinterpret_cast<const void*>(3 * sizeof(float)));
        gl_.EnableVertexAttribArray(0);
        gl_.EnableVertexAttribArray(1);
        if (GLenum e = gl_.GetError(); e != GL_NO_ERROR)
            throw std::runtime_error("GL error " + std::to_string(e) + " setting up the context");
    } catch (...) {
        ::OSMesaDestroyContext(context_);
        throw;
    }
}

const Program& Context::program(int light_count) {
    if (light_count < 0 || light_count > QR3D_MAX_LIGHTS)
        throw std::runtime_error(std::to_string(light_count) + " lights, at most " +
                                 std::to_string(QR3D_MAX_LIGHTS));
    Program& p = programs_[light_count];
    if (p.id == 0) p = build_program(gl_, light_count);
    return p;
}

// GL calls that reach some other library (a libGL loaded first) draw nothing and
// return blank images; clearing OSMesa's own buffer and reading it back catches that.
// OSMesaMakeCurrent points the buffer at the caller's memory, so no other context is made
// current until the clear has been read.
void Context::check_clear_reaches_buffer() {
    const std::lock_guard lock(binding_mutex());
    bind();
    gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl_.ClearColor(0.0f, 1.0f, 0.0f, 1.0f);
    gl_.Clear(GL_COLOR_BUFFER_BIT);
    gl_.Finish();
    const unsigned char* p = dummy_buffer_;
    if (p[0] != 0 || p[1] != 255 || p[2] != 0 || p[3] != 255)
        throw std::runtime_error(
            "OSMesa context self-test failed: a clear did not reach its "
            "buffer (is another GL library interposing?)");
}

void Context::bind() {
    if (!::OSMesaMakeCurrent(context_, dummy_buffer_, GL_UNSIGNED_BYTE, 4, 4))
        throw std::runtime_error("OSMesaMakeCurrent failed");
}

void Context::make_current() {
    const std::lock_guard lock(binding_mutex());
    bind();
}

void Context::release() { ::OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0); }

void Context::release_draw_target() {
    if (draw_fbo_ == 0) return;
    gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl_.DeleteFramebuffers(1, &draw_fbo_);
    if (samples_ > 1)
        gl_.DeleteTextures(1, &draw_color_);
    else
        gl_.DeleteRenderbuffers(1, &draw_color_);
    gl_.DeleteRenderbuffers(1, &draw_depth_);
    draw_fbo_ = draw_color_ = draw_depth_ = 0;
    draw_width_ = draw_height_ = samples_ = 0;
    passes_ = 1;
}

void Context::release_read_target() {
    if (read_fbo_ == 0) return;
    gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl_.DeleteFramebuffers(1, &read_fbo_);
    gl_.DeleteRenderbuffers(1, &read_color_);
    read_fbo_ = read_color_ = 0;
    width_ = height_ = 0;
}

namespace {

// A framebuffer of the colour renderbuffer (or texture of that target, when not 0) and
// the depth renderbuffer (0: none), bound.
GLuint make_framebuffer(const Functions& gl, GLuint color, GLenum texture_target, GLuint depth) {
    GLuint fbo = 0;
    gl.GenFramebuffers(1, &fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    if (texture_target != 0)
        gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, texture_target, color, 0);
    else
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
    if (depth != 0)
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    return fbo;
}

void storage(const Functions& gl, GLuint buffer, GLsizei samples, GLenum format, int w, int h) {
    gl.BindRenderbuffer(GL_RENDERBUFFER, buffer);
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, w, h);
}

// A multisampled RGBA8 texture, bound; its sample count is the driver's choice (llvmpipe
// gives 4 for 2). Fixed sample locations, as a framebuffer that mixes it with a
// renderbuffer must have.
GLuint multisampled_texture(const Functions& gl, GLsizei samples, int w, int h) {
    GLuint texture = 0;
    gl.GenTextures(1, &texture);
    gl.BindTexture(GL_TEXTURE_2D_MULTISAMPLE, texture);
    gl.TexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples, GL_RGBA8, w, h, GL_TRUE);
    return texture;
}

// A single-sampled RGBA8 texture of one level, bound, read by texelFetch.
GLuint single_sampled_texture(const Functions& gl, int w, int h) {
    GLuint texture = 0;
    gl.GenTextures(1, &texture);
    gl.BindTexture(GL_TEXTURE_2D, texture);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);  // complete without mipmaps
    return texture;
}

// The multisampled target's side for a region's side: rounded up to llvmpipe's 64-pixel
// tiles, so that it is reallocated only when the region crosses a tile boundary.
int tiled(int side) { return std::max(64, (side + 63) / 64 * 64); }

// A target is kept for a smaller region, and a new one covers the old one too, while it
// is at most this many times the region's area: a turning body's region crosses tile
// boundaries back and forth, and each new target is memory the process faults in afresh
// (docs/design.md §4), while a whole clear of a few more tiles costs little.
constexpr long kept_area_factor = 4;

bool within_area(int w, int h, int need_w, int need_h) {
    return long(w) * h <= kept_area_factor * long(need_w) * need_h;
}

}  // namespace

void Context::make_read_target(int width, int height) {
    if (read_fbo_ != 0 && width == width_ && height == height_) return;
    release_read_target();
    gl_.GenRenderbuffers(1, &read_color_);
    storage(gl_, read_color_, 0, GL_RGBA8, width, height);
    read_fbo_ = make_framebuffer(gl_, read_color_, 0, 0);
    width_ = width;
    height_ = height;
    if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        release_read_target();
        throw std::runtime_error("incomplete framebuffer for " + std::to_string(width) + "x" +
                                 std::to_string(height));
    }
}

void Context::make_draw_target(int w, int h, int samples, int passes) {
    // A pass's part starts where the frame's own region would end, not at the kept
    // target's width: the viewport's origin, and so every pixel, is then the same for
    // any target that holds the frame.
    pass_width_ = w;
    pass_height_ = h;
    if (draw_fbo_ != 0 && samples == samples_ && passes == passes_) {
        if (w <= draw_width_ && h <= draw_height_ && within_area(draw_width_, draw_height_, w, h))
            return;
        const int both_w = std::max(w, draw_width_), both_h = std::max(h, draw_height_);
        if (passes * both_w <= max_size_ && within_area(both_w, both_h, w, h))
            w = both_w, h = both_h;
    }
    release_draw_target();
    // Multisampled colour, and passes side by side, are a texture, which the resolve's
    // shader reads; single-sampled colour is a renderbuffer, copied by a blit.
    const bool multisampled = samples > 1 && passes == 1;
    const GLsizei ms = multisampled ? samples : 0;
    GLenum texture_target = 0;
    if (passes > 1) {
        draw_color_ = single_sampled_texture(gl_, passes * w, h);
        texture_target = GL_TEXTURE_2D;
    } else if (multisampled) {
        draw_color_ = multisampled_texture(gl_, ms, w, h);
        texture_target = GL_TEXTURE_2D_MULTISAMPLE;
    } else {
        gl_.GenRenderbuffers(1, &draw_color_);
        storage(gl_, draw_color_, 0, GL_RGBA8, w, h);
    }
    gl_.GenRenderbuffers(1, &draw_depth_);
    storage(gl_, draw_depth_, ms, GL_DEPTH_COMPONENT24, passes * w, h);
    draw_fbo_ = make_framebuffer(gl_, draw_color_, texture_target, draw_depth_);
    draw_width_ = w;
    draw_height_ = h;
    samples_ = samples;
    passes_ = passes;
    if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        release_draw_target();
        throw std::runtime_error("incomplete framebuffer for " + std::to_string(w) + "x" +
                                 std::to_string(h) + " with " + std::to_string(samples) +
                                 " samples");
    }
    if (multisampled) {
        GLint actual = 0;
        gl_.GetTexLevelParameteriv(GL_TEXTURE_2D_MULTISAMPLE, 0, GL_TEXTURE_SAMPLES, &actual);
        use_resolve_program(actual, false);
    } else if (passes > 1) {
        use_resolve_program(passes, true);
    }
}

void Context::use_resolve_program(int samples, bool side_by_side) {
    if (resolve_.samples == samples && resolve_.side_by_side == side_by_side) return;
    if (resolve_.id != 0) gl_.DeleteProgram(resolve_.id);
    resolve_ = {};  // a build that throws leaves no deleted program here
    resolve_ = build_resolve_program(gl_, samples, side_by_side);
}

void Context::bind_targets(int width, int height, int samples, const int32_t region[4]) {
    // Two samples are two passes at 1x, one beside the other in a target twice as wide
    // (where that fits the driver's limit; else its multisampling, which rounds 2 up).
    const int w = std::min(tiled(region[2]), max_size_), h = std::min(tiled(region[3]), max_size_);
    const int passes = samples == 2 && 2 * w <= max_size_ ? 2 : 1;
    if (passes == 1 && samples > 1 && samples > max_samples_)
        throw std::runtime_error(std::to_string(samples) +
                                 " samples requested, the driver "
                                 "offers at most " +
                                 std::to_string(max_samples_));
    if (width > max_size_ || height > max_size_)
        throw std::runtime_error("image size " + std::to_string(width) + "x" +
                                 std::to_string(height) + " exceeds the driver's limit " +
                                 std::to_string(max_size_));
    make_read_target(width, height);
    // Clearing a whole target is llvmpipe's fast path (a clear binned per tile); a
    // scissored clear is drawn as a quad, sample by sample. So the multisampled target
    // is only as large as the region, and is cleared whole.
    make_draw_target(w, h, samples, passes);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);
    region_x_ = region[0];
    region_y_ = region[1];
    begin_pass(0);
}

void Context::begin_pass(int pass) {
    // The image's pixel (x, y) lands on the target's (x - region x + pass * pass width,
    // y - region y); the scissor keeps a pass to its part, as the region's margin of 2
    // pixels around the draws (covered_region, render3d/detail/frame.cpp) already does.
    const int x = pass * pass_width_;
    gl_.Viewport(x - region_x_, -region_y_, width_, height_);
    if (passes_ == 1) return;
    gl_.Enable(GL_SCISSOR_TEST);
    gl_.Scissor(x, 0, pass_width_, pass_height_);
}

void Context::resolve(const int32_t region[4]) {
    const int x = region[0], y = region[1], w = region[2], h = region[3];
    if (samples_ <= 1) {
        gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_);
        gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, read_fbo_);
        gl_.Clear(GL_COLOR_BUFFER_BIT);
        if (w > 0 && h > 0)
            gl_.BlitFramebuffer(0, 0, w, h, x, y, x + w, y + h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, read_fbo_);
        return;
    }
    // The shader's resolve, not a blit: Mesa's blit compiles its own shader in every
    // process, about 27 ms of LLVM on a thread's first frame (docs/design.md §4).
    gl_.BindFramebuffer(GL_FRAMEBUFFER, read_fbo_);
    gl_.Disable(GL_SCISSOR_TEST);
    gl_.Clear(GL_COLOR_BUFFER_BIT);
    if (w <= 0 || h <= 0) return;
    gl_.Viewport(x, y, w, h);
    gl_.Disable(GL_DEPTH_TEST);
    gl_.Disable(GL_BLEND);
    gl_.Disable(GL_CULL_FACE);
    gl_.UseProgram(resolve_.id);
    gl_.Uniform2i(resolve_.origin, x, y);
    if (resolve_.side_by_side) gl_.Uniform1i(resolve_.pass_width, pass_width_);
    gl_.BindTexture(resolve_.side_by_side ? GL_TEXTURE_2D : GL_TEXTURE_2D_MULTISAMPLE, draw_color_);
    gl_.BindVertexArray(resolve_vertex_array_);
    gl_.DrawArrays(GL_TRIANGLE_STRIP, 0, 4);
}

void Context::reserve_buffers(std::size_t vertex_bytes, std::size_t index_bytes) {
    auto grow = [&](GLenum target, std::size_t need, std::size_t& capacity) {
        if (need <= capacity) return;
        capacity = std::max(need, capacity + capacity / 2);
        gl_.BufferData(target, GLsizeiptr(capacity), nullptr, GL_DYNAMIC_DRAW);
    };
    gl_.BindVertexArray(vertex_array_);
    gl_.BindBuffer(GL_ARRAY_BUFFER, vertex_buffer_);
    grow(GL_ARRAY_BUFFER, vertex_bytes, vertex_capacity_);
    grow(GL_ELEMENT_ARRAY_BUFFER, index_bytes, index_capacity_);
}

}  // namespace quartic::render3d::gl
