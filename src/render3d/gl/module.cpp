// The entry point of quartic_render3d_gl.so: the one exported symbol returns the API
// table; every call catches its exceptions and reports them as text.
#include "render3d/gl/context.hpp"
#include "render3d/gl/draw.hpp"
#include "render3d/module_abi.h"

#include <cstdio>
#include <exception>
#include <string>

namespace quartic::render3d::gl {
namespace {

void write(char* out, size_t size, const std::string& text) {
    if (out != nullptr && size > 0) std::snprintf(out, size, "%s", text.c_str());
}

template <class Body>
int guarded(char* error, size_t error_size, Body body) {
    try {
        body();
        return 0;
    } catch (const std::exception& e) {
        write(error, error_size, e.what());
    } catch (...) {
        write(error, error_size, "unknown failure in the GL module");
    }
    return 1;
}

int render(const qr3d_frame* frame, uint8_t* rgba, char* error, size_t error_size) {
    return guarded(error, error_size, [&] {
        if (frame == nullptr || rgba == nullptr) throw std::runtime_error("null argument");
        if (frame->abi_version != QR3D_ABI_VERSION)
            throw std::runtime_error("frame of ABI version " + std::to_string(frame->abi_version) +
                                     ", module has " + std::to_string(QR3D_ABI_VERSION));
        draw_frame(thread_context(), *frame, rgba);
    });
}

int describe(char* text, size_t text_size, char* error, size_t error_size) {
    return guarded(error, error_size, [&] {
        const Functions& gl = thread_context().gl();
        auto str = [&](GLenum name) {
            const GLubyte* s = gl.GetString(name);
            return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
        };
        write(text, text_size, str(GL_RENDERER) + "; " + str(GL_VERSION));
    });
}

const qr3d_api api_table = {QR3D_ABI_VERSION, &render, &describe};

}  // namespace
}  // namespace quartic::render3d::gl

extern "C" __attribute__((visibility("default"))) const qr3d_api* quartic_render3d_gl_api() {
    return &quartic::render3d::gl::api_table;
}
