// SPDX-License-Identifier: BSD-3-Clause
#include "render3d/camera.hpp"

#include "render3d/error.hpp"

#include <cmath>
#include <numbers>
#include <string>

namespace quartic::render3d {

Camera orbit_camera(Vec3 target, double distance, double azimuth_degrees,
                    double elevation_degrees) {
    double az = azimuth_degrees * std::numbers::pi / 180;
    double el = elevation_degrees * std::numbers::pi / 180;
    Camera c;
    c.target = target;
    c.eye = target +
            Vec3{std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)} * distance;
    c.up = {0, 0, 1};
    return c;
}

void check_camera(const Camera& c, const char* caller) {
    std::string where = std::string(caller) + ": camera ";
    if (!is_finite(c.eye) || !is_finite(c.target) || !is_finite(c.up))
        throw Error(where + "has a non-finite eye, target or up");
    Vec3 forward = c.target - c.eye;
    if (length(forward) == 0) throw Error(where + "eye and target coincide");
    if (length(cross(normalize(forward), normalize(c.up))) < 1e-9)
        throw Error(where + "up is zero or parallel to the view direction");
    if (!(c.z_near > 0 && c.z_far > c.z_near && std::isfinite(c.z_far)))
        throw Error(where + "needs 0 < z_near < z_far, got " + std::to_string(c.z_near) + ", " +
                    std::to_string(c.z_far));
    if (c.projection == Projection::perspective && !(c.fov_y_degrees > 0 && c.fov_y_degrees < 180))
        throw Error(where + "fov_y_degrees " + std::to_string(c.fov_y_degrees) +
                    " is not in (0, 180)");
    if (c.projection == Projection::orthographic &&
        !(c.ortho_height > 0 && std::isfinite(c.ortho_height)))
        throw Error(where + "ortho_height " + std::to_string(c.ortho_height) +
                    " must be finite and > 0");
}

Mat4 view_matrix(const Camera& c) {
    Vec3 f = normalize(c.target - c.eye);
    Vec3 s = normalize(cross(f, c.up));
    Vec3 u = cross(s, f);
    // Rows: right, up, backwards; the last column moves the eye to the origin.
    Mat4 v;
    const Vec3 rows[3] = {s, u, -f};
    for (int i = 0; i < 3; ++i) {
        v(i, 0) = rows[i].x;
        v(i, 1) = rows[i].y;
        v(i, 2) = rows[i].z;
        v(i, 3) = -dot(rows[i], c.eye);
    }
    return v;
}

Mat4 projection_matrix(const Camera& c, double aspect) {
    double n = c.z_near, f = c.z_far;
    Mat4 p;
    if (c.projection == Projection::perspective) {
        double k = 1 / std::tan(c.fov_y_degrees * std::numbers::pi / 360);
        p(0, 0) = k / aspect;
        p(1, 1) = k;
        p(2, 2) = (f + n) / (n - f);
        p(2, 3) = 2 * f * n / (n - f);
        p(3, 2) = -1;
        p(3, 3) = 0;
    } else {
        double h = c.ortho_height / 2, w = h * aspect;
        p(0, 0) = 1 / w;
        p(1, 1) = 1 / h;
        p(2, 2) = -2 / (f - n);
        p(2, 3) = -(f + n) / (f - n);
    }
    return p;
}

ImagePoint project(const Camera& c, int width, int height, Vec3 point) {
    check_camera(c, "render3d::project");
    if (width <= 0 || height <= 0)
        throw Error("render3d::project: image size " + std::to_string(width) + "x" +
                    std::to_string(height) + " is not positive");
    Mat4 view = view_matrix(c);
    Vec3 eye_space = transform_point(view, point);
    Vec4 clip = projection_matrix(c, double(width) / height) *
                Vec4{eye_space.x, eye_space.y, eye_space.z, 1.0};
    ImagePoint r;
    r.distance = -eye_space.z;
    r.in_front = r.distance > 0;
    if (clip.w == 0) return r;
    double nx = clip.x / clip.w, ny = clip.y / clip.w, nz = clip.z / clip.w;
    r.x = (nx + 1) / 2 * width;
    r.y = (1 - ny) / 2 * height;
    r.depth = (nz + 1) / 2;
    r.in_view = r.in_front && std::abs(nx) <= 1 && std::abs(ny) <= 1 && std::abs(nz) <= 1;
    return r;
}

}  // namespace quartic::render3d
