// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Indexed triangle meshes with per-vertex normals, in single precision (what the GPU
// takes). Triangles wind counter-clockwise seen from outside, normals point outward.
#include "render3d/linalg.hpp"

#include <cstdint>
#include <vector>

namespace quartic::render3d {

struct Vertex {
    float position[3];
    float normal[3];  // unit length
};
static_assert(sizeof(Vertex) == 6 * sizeof(float), "Vertex must be six packed floats");

struct Mesh {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;  // three per triangle
    // A closed surface seen only from outside: the renderer skips its back faces (half
    // the rasterization). Set by the closed primitives; an open tube leaves it false.
    bool closed = false;

    std::size_t triangle_count() const { return indices.size() / 3; }
    Vec3 position(std::uint32_t i) const;
    Vec3 normal(std::uint32_t i) const;
    // Appends a vertex and returns its index.
    std::uint32_t add_vertex(Vec3 position, Vec3 normal);
    void add_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c);
};

// Appends the vertices and triangles of part to mesh; the result is closed if both are
// (an empty one counts as closed).
void append(Mesh& mesh, const Mesh& part);
// The mesh under an affine transform: positions by a, normals by its normal matrix
// (renormalized); a mirroring transform (det < 0) flips the winding to stay outward.
Mesh transformed(const Mesh& mesh, const Mat4& a);

// Throws Error naming caller unless the mesh is non-empty, its index count is a
// multiple of three, every index is in range and every coordinate finite.
void check_mesh(const Mesh& mesh, const char* caller);

// The enclosed volume by the divergence theorem, (1/6) sum of p0 . (p1 x p2) over the
// triangles: exact for a closed, outward-wound polyhedron.
double enclosed_volume(const Mesh& mesh);
// The axis-aligned bounds of the positions as {min, max}.
struct Bounds {
    Vec3 min, max;
    Vec3 centre() const { return (min + max) * 0.5; }
};
Bounds bounds(const Mesh& mesh);

}  // namespace quartic::render3d
