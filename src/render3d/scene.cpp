// SPDX-License-Identifier: BSD-3-Clause
#include "render3d/scene.hpp"

namespace quartic::render3d {

std::vector<Light> default_lights() {
    return {Light{{-0.4, 0.6, 1.0}, {0.75, 0.75, 0.75}, true},
            Light{{0.6, -0.4, 0.5}, {0.25, 0.25, 0.25}, true}};
}

Object& Scene::add(Mesh mesh, const Mat4& transform, const Material& material) {
    return add(std::make_shared<const Mesh>(std::move(mesh)), transform, material);
}

Object& Scene::add(std::shared_ptr<const Mesh> mesh, const Mat4& transform,
                   const Material& material) {
    objects.push_back({std::move(mesh), transform, material});
    return objects.back();
}

}  // namespace quartic::render3d
