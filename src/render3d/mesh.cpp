// SPDX-License-Identifier: BSD-3-Clause
#include "render3d/mesh.hpp"

#include "render3d/error.hpp"

#include <algorithm>
#include <limits>
#include <string>

namespace quartic::render3d {

Vec3 Mesh::position(std::uint32_t i) const {
    const float* p = vertices[i].position;
    return {p[0], p[1], p[2]};
}

Vec3 Mesh::normal(std::uint32_t i) const {
    const float* n = vertices[i].normal;
    return {n[0], n[1], n[2]};
}

std::uint32_t Mesh::add_vertex(Vec3 p, Vec3 n) {
    n = normalize(n);
    vertices.push_back(
        {{float(p.x), float(p.y), float(p.z)}, {float(n.x), float(n.y), float(n.z)}});
    return std::uint32_t(vertices.size() - 1);
}

void Mesh::add_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    indices.insert(indices.end(), {a, b, c});
}

void append(Mesh& mesh, const Mesh& part) {
    mesh.closed = (mesh.closed || mesh.indices.empty()) && (part.closed || part.indices.empty());
    auto base = std::uint32_t(mesh.vertices.size());
    mesh.vertices.insert(mesh.vertices.end(), part.vertices.begin(), part.vertices.end());
    for (std::uint32_t i : part.indices) mesh.indices.push_back(base + i);
}

Mesh transformed(const Mesh& mesh, const Mat4& a) {
    Mat3 n = normal_matrix(a);
    Mesh out;
    out.vertices.reserve(mesh.vertices.size());
    for (std::uint32_t i = 0; i < mesh.vertices.size(); ++i)
        out.add_vertex(transform_point(a, mesh.position(i)), n * mesh.normal(i));
    out.indices = mesh.indices;
    out.closed = mesh.closed;
    if (determinant(linear_part(a)) < 0)
        for (std::size_t t = 0; t + 2 < out.indices.size(); t += 3)
            std::swap(out.indices[t + 1], out.indices[t + 2]);
    return out;
}

void check_mesh(const Mesh& mesh, const char* caller) {
    std::string where = std::string(caller) + ": ";
    if (mesh.vertices.empty() || mesh.indices.empty()) throw Error(where + "empty mesh");
    if (mesh.indices.size() % 3 != 0)
        throw Error(where + "index count " + std::to_string(mesh.indices.size()) +
                    " is not a multiple of 3");
    for (std::uint32_t i : mesh.indices)
        if (i >= mesh.vertices.size())
            throw Error(where + "index " + std::to_string(i) + " out of range (" +
                        std::to_string(mesh.vertices.size()) + " vertices)");
    for (std::uint32_t i = 0; i < mesh.vertices.size(); ++i)
        if (!is_finite(mesh.position(i)) || !is_finite(mesh.normal(i)))
            throw Error(where + "vertex " + std::to_string(i) + " is not finite");
}

double enclosed_volume(const Mesh& mesh) {
    double sum = 0;
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        Vec3 p0 = mesh.position(mesh.indices[t]);
        Vec3 p1 = mesh.position(mesh.indices[t + 1]);
        Vec3 p2 = mesh.position(mesh.indices[t + 2]);
        sum += dot(p0, cross(p1, p2));
    }
    return sum / 6.0;
}

Bounds bounds(const Mesh& mesh) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    Bounds b{{inf, inf, inf}, {-inf, -inf, -inf}};
    for (std::uint32_t i = 0; i < mesh.vertices.size(); ++i) {
        Vec3 p = mesh.position(i);
        b.min = {std::min(b.min.x, p.x), std::min(b.min.y, p.y), std::min(b.min.z, p.z)};
        b.max = {std::max(b.max.x, p.x), std::max(b.max.y, p.y), std::max(b.max.z, p.z)};
    }
    return b;
}

}  // namespace quartic::render3d
