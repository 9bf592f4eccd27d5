// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Closed primitive meshes, outward normals, smooth-shaded curved sides and flat faces.
// Place them with transformed() or an Object's transform.
#include "render3d/mesh.hpp"

namespace quartic::render3d {

// An axis-aligned box of the given edge lengths, centred on the origin; 24 vertices
// (flat faces), 12 triangles. Volume size.x * size.y * size.z.
Mesh box(Vec3 size);

// A UV sphere centred on the origin with `segments` meridians (>= 3) and `rings`
// latitude bands (>= 2), poles on the z axis. Inscribed: its vertices lie on the sphere.
Mesh sphere(double radius, int segments = 48, int rings = 24);

// A closed cylinder on the z axis from z = -height/2 to height/2; its cross-section is
// the regular `segments`-gon inscribed in the circle of the radius.
Mesh cylinder(double radius, double height, int segments = 48);

// A closed cone with its base (radius) in the plane z = 0 and its apex at z = height.
Mesh cone(double radius, double height, int segments = 48);

struct ArrowStyle {
    double shaft_radius = 0.03;
    double head_radius = 0.07;
    double head_length = 0.2;  // clipped to the arrow's length
    int segments = 32;
};

// A cylinder shaft from `from` plus a cone head ending at `to`.
Mesh arrow(Vec3 from, Vec3 to, const ArrowStyle& style = {});

}  // namespace quartic::render3d
