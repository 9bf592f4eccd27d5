// SPDX-License-Identifier: BSD-3-Clause
// The entry point of quartic_render3d_gl.so: the one exported symbol returns the API
// table of the version asked; every call catches its exceptions and reports them as text
// (plugin/boundary.hpp).
#include "render3d/gl/context.hpp"
#include "render3d/gl/draw.hpp"
#include "render3d/gl/pool.hpp"
#include "render3d/module_abi.h"
#include "plugin/boundary.hpp"

#include <stdexcept>
#include <string>

namespace quartic::render3d::gl {
namespace {

constexpr const char* unknown = "unknown failure in the GL module";
// describe lends a context kept for four samples, as stills take: one used again.
constexpr int describe_samples = 4;

int render(const qr3d_frame* frame, uint8_t* rgba, char* error, size_t error_size) {
    return plugin::guarded(error, error_size, unknown, [&] {
        if (frame == nullptr || rgba == nullptr) throw std::runtime_error("null argument");
        // The contexts are kept by sample count (pool.hpp): only counts the loader passes.
        const int n = frame->samples;
        if (n != 1 && n != 2 && n != 4 && n != 8)
            throw std::runtime_error("samples " + std::to_string(n) + " is not 1, 2, 4 or 8");
        const LeasedContext context(n);
        draw_frame(*context, *frame, rgba);
    });
}

int describe(char* text, size_t text_size, char* error, size_t error_size) {
    return plugin::guarded(error, error_size, unknown, [&] {
        const LeasedContext context(describe_samples);
        const Functions& gl = context->gl();
        auto str = [&](GLenum name) {
            const GLubyte* s = gl.GetString(name);
            return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
        };
        plugin::write_text(text, text_size, str(GL_RENDERER) + "; " + str(GL_VERSION));
    });
}

const qr3d_api api_table = {QR3D_ABI_VERSION, &render, &describe};

}  // namespace
}  // namespace quartic::render3d::gl

extern "C" __attribute__((visibility("default"))) const qr3d_api* quartic_render3d_gl_api(
    uint32_t abi_version) {
    return quartic::plugin::table_of_version(quartic::render3d::gl::api_table, abi_version);
}
