#include "render3d/renderer.hpp"

#include "render3d/detail/frame.hpp"
#include "render3d/detail/module_loader.hpp"
#include "render3d/error.hpp"

namespace quartic::render3d {
namespace {

constexpr std::size_t message_size = 1024;

}  // namespace

Image render(const Scene& scene, const RenderOptions& options) {
    detail::FrameData data = detail::build_frame(scene, options);
    const qr3d_api* api = detail::load_module().api;
    Image image;
    image.width = options.width;
    image.height = options.height;
    image.rgba.resize(std::size_t(options.width) * options.height * 4);
    char message[message_size] = "";
    if (api->render(&data.frame, image.rgba.data(), message, sizeof message) != 0)
        throw Error(std::string("render3d::render: ") + message);
    unpremultiply(image.rgba.data(), std::size_t(options.width) * options.height);
    return image;
}

std::string renderer_description() {
    const qr3d_api* api = detail::load_module().api;
    char text[message_size] = "", message[message_size] = "";
    if (api->describe(text, sizeof text, message, sizeof message) != 0)
        throw Error(std::string("render3d::renderer_description: ") + message);
    return text;
}

std::string module_path() { return detail::load_module().path; }

}  // namespace quartic::render3d
