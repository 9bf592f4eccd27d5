// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A look-at camera with a perspective or orthographic lens, and the projection of 3D
// points to image pixels under it (for labels drawn over the rendered view).
#include "render3d/linalg.hpp"

namespace quartic::render3d {

enum class Projection { perspective, orthographic };

struct Camera {
    Vec3 eye{0, 0, 5};
    Vec3 target{0, 0, 0};
    Vec3 up{0, 1, 0};  // need not be perpendicular to the view direction, not parallel
    Projection projection = Projection::perspective;
    double fov_y_degrees = 35;  // perspective: the full vertical angle of view
    double ortho_height = 2;    // orthographic: the visible height in world units
    double z_near = 0.1;        // clipping distances along the view direction
    double z_far = 100;
};

// A camera at `distance` from target, seen from azimuth (about +z, from +x) and
// elevation (above the xy plane) in degrees, with +z up on screen.
Camera orbit_camera(Vec3 target, double distance, double azimuth_degrees, double elevation_degrees);

// Throws Error naming caller for a degenerate camera (eye on target, up parallel to the
// view direction, bad angle, height or clipping distances).
void check_camera(const Camera& camera, const char* caller);

// World to eye coordinates (gluLookAt): the camera looks down -z with y up.
Mat4 view_matrix(const Camera& camera);
// Eye to clip coordinates (gluPerspective / glOrtho) for width / height = aspect.
Mat4 projection_matrix(const Camera& camera, double aspect);

// Where a 3D point lands in a width x height image rendered with the same camera.
// x runs right and y DOWN from the image's top-left corner in pixels; pixel (i, j)
// (column i, row j from the top) covers [i, i+1) x [j, j+1), so its centre is
// (i + 0.5, j + 0.5). depth is the window depth in [0, 1] the depth buffer stores
// (0 at z_near, 1 at z_far); distance is how far in front of the camera the point is
// along the view direction (negative behind).
struct ImagePoint {
    double x = 0, y = 0;
    double depth = 0;
    double distance = 0;
    bool in_front = false;  // distance > 0: x and y are meaningful
    bool in_view = false;   // inside the view volume: within the image and clip range
};
ImagePoint project(const Camera& camera, int width, int height, Vec3 point);

}  // namespace quartic::render3d
