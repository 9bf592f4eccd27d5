// SPDX-License-Identifier: BSD-3-Clause
#include "render3d/detail/frame.hpp"

#include "render3d/error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace quartic::render3d::detail {
namespace {

constexpr const char* caller = "render3d::render";

[[noreturn]] void fail(const std::string& what) { throw Error(std::string(caller) + ": " + what); }

bool unit(double v) { return v >= 0 && v <= 1; }  // false for NaN

void check_options(const RenderOptions& o) {
    if (o.width < 1 || o.width > 16384 || o.height < 1 || o.height > 16384)
        fail("image size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
             " is not in 1..16384");
    if (o.samples != 1 && o.samples != 2 && o.samples != 4 && o.samples != 8)
        fail("samples " + std::to_string(o.samples) + " is not 1, 2, 4 or 8");
}

void check_material(const Material& m, const std::string& where) {
    const Rgba& c = m.color;
    if (!(unit(c.r) && unit(c.g) && unit(c.b) && unit(c.a)))
        fail(where + ": colour channels must be in [0, 1]");
    if (!(m.specular >= 0 && std::isfinite(m.specular)))
        fail(where + ": specular " + std::to_string(m.specular) + " must be finite and >= 0");
    if (!(m.shininess > 0 && std::isfinite(m.shininess)))
        fail(where + ": shininess " + std::to_string(m.shininess) + " must be finite and > 0");
}

void copy(float* out, const double* in, int n) {
    for (int i = 0; i < n; ++i) out[i] = float(in[i]);
}

double eye_depth_of_centre(const Object& o, const Mat4& view) {
    return transform_point(view * o.transform, bounds(*o.mesh).centre()).z;
}

}  // namespace

std::array<int, 4> covered_region(const Scene& scene, const std::vector<std::size_t>& objects,
                                  int width, int height) {
    const std::array<int, 4> whole{0, 0, width, height};
    const Camera& c = scene.camera;
    Mat4 view = view_matrix(c);
    Mat4 projection = projection_matrix(c, double(width) / height);
    double x0 = width, y0 = height, x1 = 0, y1 = 0;
    for (std::size_t i : objects) {
        const Object& o = scene.objects[i];
        Bounds b = bounds(*o.mesh);
        Mat4 model_view = view * o.transform;
        for (int k = 0; k < 8; ++k) {
            Vec3 corner{k & 1 ? b.max.x : b.min.x, k & 2 ? b.max.y : b.min.y,
                        k & 4 ? b.max.z : b.min.z};
            Vec3 e = transform_point(model_view, corner);
            if (c.projection == Projection::perspective && -e.z < c.z_near) return whole;
            Vec4 clip = projection * Vec4{e.x, e.y, e.z, 1.0};
            double x = (clip.x / clip.w + 1) / 2 * width;
            double y = (clip.y / clip.w + 1) / 2 * height;
            x0 = std::min(x0, x);
            x1 = std::max(x1, x);
            y0 = std::min(y0, y);
            y1 = std::max(y1, y);
        }
    }
    const double margin = 2;
    int left = int(std::clamp(std::floor(x0 - margin), 0.0, double(width)));
    int bottom = int(std::clamp(std::floor(y0 - margin), 0.0, double(height)));
    int right = int(std::clamp(std::ceil(x1 + margin), 0.0, double(width)));
    int top = int(std::clamp(std::ceil(y1 + margin), 0.0, double(height)));
    if (right <= left || top <= bottom) return {0, 0, 0, 0};
    return {left, bottom, right - left, top - bottom};
}

std::vector<std::size_t> draw_order(const Scene& scene) {
    std::vector<std::size_t> opaque, translucent;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        double a = scene.objects[i].material.color.a;
        if (a >= 1)
            opaque.push_back(i);
        else if (a > 0)
            translucent.push_back(i);
    }
    Mat4 view = view_matrix(scene.camera);
    std::vector<double> z(scene.objects.size());
    for (std::size_t i : translucent) z[i] = eye_depth_of_centre(scene.objects[i], view);
    // Eye space looks down -z: the most negative z is the farthest.
    std::stable_sort(translucent.begin(), translucent.end(),
                     [&](std::size_t a, std::size_t b) { return z[a] < z[b]; });
    opaque.insert(opaque.end(), translucent.begin(), translucent.end());
    return opaque;
}

namespace {

// Everything of the scene the options and camera do not cover: the lights' count, each
// object's mesh, transform and material, the background and ambient colours.
void check_scene(const Scene& scene) {
    if (scene.lights.size() > std::size_t(max_lights))
        fail(std::to_string(scene.lights.size()) + " lights, at most " +
             std::to_string(max_lights));
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& o = scene.objects[i];
        std::string where = "object " + std::to_string(i);
        if (!o.mesh) fail(where + ": no mesh");
        check_mesh(*o.mesh, (std::string(caller) + ": " + where).c_str());
        if (!is_finite(o.transform)) fail(where + ": non-finite transform");
        check_material(o.material, where);
    }
    const Rgba& bg = scene.background;
    if (!(unit(bg.r) && unit(bg.g) && unit(bg.b) && unit(bg.a)))
        fail("background channels must be in [0, 1]");
    const Rgb& am = scene.ambient;
    if (!(unit(am.r) && unit(am.g) && unit(am.b))) fail("ambient channels must be in [0, 1]");
}

// The image's size, samples, projection, background and ambient light.
void fill_settings(qr3d_frame& f, const Scene& scene, const RenderOptions& options) {
    f.width = options.width;
    f.height = options.height;
    f.samples = options.samples;
    copy(f.projection,
         projection_matrix(scene.camera, double(options.width) / options.height).m.data(), 16);
    f.orthographic = scene.camera.projection == Projection::orthographic;
    const Rgba& bg = scene.background;
    const Rgb& am = scene.ambient;
    const double background[4] = {bg.r, bg.g, bg.b, bg.a};
    const double ambient[3] = {am.r, am.g, am.b};
    copy(f.background, background, 4);
    copy(f.ambient, ambient, 3);
}

// The lights in eye space (a light that follows the camera is given there already).
void fill_lights(qr3d_frame& f, const Scene& scene, const Mat4& view) {
    Mat3 view_rotation = linear_part(view);
    f.light_count = int32_t(scene.lights.size());
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& l = scene.lights[i];
        std::string where = "light " + std::to_string(i);
        if (!is_finite(l.direction) || length(l.direction) == 0)
            fail(where + ": direction must be finite and non-zero");
        if (!(unit(l.color.r) && unit(l.color.g) && unit(l.color.b)))
            fail(where + ": colour channels must be in [0, 1]");
        Vec3 d = normalize(l.follows_camera ? l.direction : view_rotation * l.direction);
        f.lights[i] = {{float(d.x), float(d.y), float(d.z)},
                       {float(l.color.r), float(l.color.g), float(l.color.b)}};
    }
}

// The draw call of object i: its mesh, model-view and normal matrices, material.
qr3d_draw draw_of(const Object& o, std::size_t i, const Mat4& view) {
    Mat4 model_view = view * o.transform;
    Mat3 normals;
    try {
        normals = normal_matrix(model_view);
    } catch (const Error&) {
        fail("object " + std::to_string(i) + ": singular transform");
    }
    qr3d_draw d{};
    d.vertices = reinterpret_cast<const float*>(o.mesh->vertices.data());
    d.vertex_count = uint32_t(o.mesh->vertices.size());
    d.indices = o.mesh->indices.data();
    d.index_count = uint32_t(o.mesh->indices.size());
    copy(d.model_view, model_view.m.data(), 16);
    copy(d.normal_matrix, normals.m.data(), 9);
    const Rgba& c = o.material.color;
    const double color[4] = {c.r, c.g, c.b, c.a};
    copy(d.color, color, 4);
    d.specular = float(o.material.specular);
    d.shininess = float(o.material.shininess);
    d.translucent = c.a < 1;
    d.mirrored = determinant(linear_part(model_view)) < 0;
    d.closed = o.mesh->closed;
    return d;
}

}  // namespace

FrameData build_frame(const Scene& scene, const RenderOptions& options) {
    check_options(options);
    check_camera(scene.camera, caller);
    check_scene(scene);
    FrameData data;
    qr3d_frame& f = data.frame;
    fill_settings(f, scene, options);
    const Mat4 view = view_matrix(scene.camera);
    fill_lights(f, scene, view);
    std::vector<std::size_t> order = draw_order(scene);
    std::array<int, 4> region = covered_region(scene, order, options.width, options.height);
    std::copy(region.begin(), region.end(), f.region);
    for (std::size_t i : order) data.draws.push_back(draw_of(scene.objects[i], i, view));
    f.draw_count = int32_t(data.draws.size());
    f.draws = data.draws.data();
    return data;
}

}  // namespace quartic::render3d::detail
