// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What to render: meshes placed by transforms with a material each, directional lights,
// a background and a camera. Plain data; render() in renderer.hpp draws it.
#include "render3d/camera.hpp"
#include "render3d/color.hpp"
#include "render3d/mesh.hpp"

#include <memory>
#include <vector>

namespace quartic::render3d {

// Blinn-Phong: ambient + diffuse in the colour, white specular highlights.
struct Material {
    Rgba color{0.7, 0.7, 0.7, 1};  // alpha < 1 makes the mesh translucent
    double specular = 0.25;        // strength of the highlight, 0 for matte
    double shininess = 32;         // Blinn-Phong exponent (> 0), larger is tighter
};

// A light at infinity. direction points from the scene towards the light (any length);
// in world coordinates, or in eye coordinates (x right, y up, z towards the viewer)
// when follows_camera is set, so the light keeps its place on screen as the camera moves.
struct Light {
    Vec3 direction{0.3, 0.5, 1};
    Rgb color{0.8, 0.8, 0.8};
    bool follows_camera = true;
};

inline constexpr int max_lights = 4;

// A key light upper left and a weak fill light lower right, both fixed to the camera.
std::vector<Light> default_lights();

struct Object {
    std::shared_ptr<const Mesh> mesh;  // shared: the same mesh may be placed many times
    Mat4 transform;                    // object to world, affine, non-singular
    Material material;
};

struct Scene {
    std::vector<Object> objects;
    std::vector<Light> lights = default_lights();  // at most max_lights
    Rgb ambient{0.25, 0.25, 0.25};
    Rgba background = transparent;
    Camera camera;

    // Adds a mesh (moved into shared storage) and returns its object.
    Object& add(Mesh mesh, const Mat4& transform = {}, const Material& material = {});
    Object& add(std::shared_ptr<const Mesh> mesh, const Mat4& transform = {},
                const Material& material = {});
};

struct RenderOptions {
    int width = 800;  // pixels, 1..16384
    int height = 600;
    // Samples a pixel: 1 (no anti-aliasing); 2, drawn as two passes at 1x sampling at
    // (-1/4, -1/4) and (+1/4, +1/4) of a pixel, as common 2x multisampling does (llvmpipe
    // has 4x only), where twice the drawn region's width fits the driver's limit (else
    // the driver's multisampling); 4 or 8, the driver's multisampling, within what it
    // offers.
    int samples = 4;
};

}  // namespace quartic::render3d
