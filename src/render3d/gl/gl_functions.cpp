// SPDX-License-Identifier: BSD-3-Clause
#include "render3d/gl/gl_functions.hpp"

#include <stdexcept>
#include <string>

namespace quartic::render3d::gl {

Functions load_functions() {
    Functions f;
#define QR3D_GL_LOAD(name)                                                           \
    f.name = reinterpret_cast<decltype(f.name)>(::OSMesaGetProcAddress("gl" #name)); \
    if (f.name == nullptr) throw std::runtime_error("OSMesa lacks gl" #name);
    QR3D_GL_FUNCTIONS(QR3D_GL_LOAD)
#undef QR3D_GL_LOAD
    return f;
}

}  // namespace quartic::render3d::gl
