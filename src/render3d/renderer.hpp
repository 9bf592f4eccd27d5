// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Off-screen rendering of a Scene with OpenGL 3.3 core on OSMesa (llvmpipe).
//
// The OpenGL code lives in a separate module, quartic_render3d_gl.so, loaded on the first
// call (plugin/loader.hpp), so programs that never render 3D do not pay libOSMesa's
// start-up cost (~60 ms, 40 MB). The module is looked for, in order:
//   1. $QUARTIC_RENDER3D_MODULE if set (then only there; a relative path is taken from
//      the current directory);
//   2. where `install` puts it, relative to the running executable (/proc/self/exe):
//      EXE_DIR/../lib/quartic-report/, or to the shared object that named itself the
//      loader's home (plugin::set_home: the Python module);
//   3. for programs of the build tree only, where the build tree put it (compiled in).
// Mesa's variables must be sanitized first, before any thread starts
// (render3d/environment.hpp): the context refuses a GALLIUM_DRIVER other than llvmpipe.
//
// The module keeps its OpenGL contexts, a few for each sample count, and lends one to the
// thread that renders for the call (gl/pool.hpp). Output is deterministic: the same scene
// and options give the same bytes, on any thread.
#include "render3d/image.hpp"
#include "render3d/scene.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace quartic::render3d {

// Renders with multisampling into an Image (bottom-up rows, straight alpha; see
// image.hpp). Throws Error for a bad scene or a GL failure, ModuleError when the module
// cannot be loaded; never returns a blank image for a failure.
Image render(const Scene& scene, const RenderOptions& options = {});

// The same picture as premultiplied 0xAARRGGBB words, top row first (the layout of
// plot::Raster and Cairo's ARGB32): each colour min(c, a) of the premultiplied c the GL
// drew, which is what premultiplying render's straight colours again gives, by
// round(s a / 255), without the round trip (image.hpp). Throws as render does.
std::vector<std::uint32_t> render_argb32(const Scene& scene, const RenderOptions& options = {});

// The GL renderer and version strings of this thread's context, e.g.
// "llvmpipe (LLVM 15.0.6, 256 bits); 4.5 (Core Profile) Mesa 22.3.6".
std::string renderer_description();

// The path of the loaded module (loading it if needed). Throws ModuleError.
std::string module_path();

}  // namespace quartic::render3d
