// SPDX-License-Identifier: BSD-3-Clause
#include "render3d/renderer.hpp"

#include "render3d/detail/frame.hpp"
#include "render3d/detail/heap.hpp"
#include "render3d/detail/module.hpp"
#include "render3d/error.hpp"
#include "render3d/module_abi.h"
#include "plugin/loader.hpp"

// QUARTIC_RENDER3D_BUILD_MODULE and QUARTIC_RENDER3D_MISSING come from
// src/render3d/CMakeLists.txt.

namespace quartic::render3d {
namespace {

constexpr std::size_t message_size = 1024;

using GlModule = plugin::Module<qr3d_api, ModuleError>;

// Never unloaded: the thread-local contexts live inside it.
GlModule& gl_module() {
    static GlModule module({"render3d", "3D module", detail::module_file_name,
                            detail::module_env_var, QUARTIC_RENDER3D_BUILD_MODULE,
                            QUARTIC_RENDER3D_MISSING, QR3D_FACTORY_SYMBOL, QR3D_ABI_VERSION});
    return module;
}

}  // namespace

std::vector<std::string> detail::module_candidates() { return gl_module().candidates(); }

namespace {

// The module's picture of a built frame into out (its width × height RGBA8 pixels): rows
// bottom-up, premultiplied.
void draw(detail::FrameData& data, std::uint8_t* out) {
    const qr3d_api& api = gl_module().table();
    detail::reserve_huge_page_heap();
    char message[message_size] = "";
    if (api.render(&data.frame, out, message, sizeof message) != 0)
        throw Error(std::string("render3d::render: ") + message);
}

}  // namespace

Image render(const Scene& scene, const RenderOptions& options) {
    detail::FrameData data = detail::build_frame(scene, options);  // checks the options
    Image image;
    image.width = options.width;
    image.height = options.height;
    image.rgba.resize(std::size_t(options.width) * options.height * 4);
    draw(data, image.rgba.data());
    unpremultiply(image.rgba.data(), std::size_t(options.width) * options.height);
    return image;
}

std::vector<std::uint32_t> render_argb32(const Scene& scene, const RenderOptions& options) {
    detail::FrameData data = detail::build_frame(scene, options);  // checks the options
    std::vector<std::uint32_t> words(std::size_t(options.width) * options.height);
    draw(data, reinterpret_cast<std::uint8_t*>(words.data()));
    rgba_to_argb32_rows(words.data(), options.width, options.height);
    return words;
}

std::string renderer_description() {
    const qr3d_api& api = gl_module().table();
    char text[message_size] = "", message[message_size] = "";
    if (api.describe(text, sizeof text, message, sizeof message) != 0)
        throw Error(std::string("render3d::renderer_description: ") + message);
    return text;
}

std::string module_path() { return gl_module().path(); }

}  // namespace quartic::render3d
