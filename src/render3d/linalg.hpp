// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Small linear algebra in double precision: 3-vectors, 4-vectors, 3x3 and 4x4 matrices
// (column-major, the OpenGL convention: element (row, col) is m[col * N + row]).
#include <array>
#include <cmath>

namespace quartic::render3d {

struct Vec3 {
    double x = 0, y = 0, z = 0;
    bool operator==(const Vec3&) const = default;
};

struct Vec4 {
    double x = 0, y = 0, z = 0, w = 0;
};

constexpr Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
constexpr Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
constexpr Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
constexpr Vec3 operator*(Vec3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
constexpr Vec3 operator*(double s, Vec3 a) { return a * s; }
constexpr Vec3 operator/(Vec3 a, double s) { return {a.x / s, a.y / s, a.z / s}; }
constexpr double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr Vec3 cross(Vec3 a, Vec3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double length(Vec3 a) { return std::sqrt(dot(a, a)); }
// a / |a|; the zero vector stays zero.
inline Vec3 normalize(Vec3 a) {
    double n = length(a);
    return n > 0 ? a / n : a;
}
inline bool is_finite(Vec3 a) {
    return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

struct Mat3 {
    std::array<double, 9> m{1, 0, 0, 0, 1, 0, 0, 0, 1};  // identity
    double operator()(int row, int col) const { return m[col * 3 + row]; }
    double& operator()(int row, int col) { return m[col * 3 + row]; }
};

struct Mat4 {
    std::array<double, 16> m{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};  // identity
    double operator()(int row, int col) const { return m[col * 4 + row]; }
    double& operator()(int row, int col) { return m[col * 4 + row]; }
};

Mat4 operator*(const Mat4& a, const Mat4& b);
Mat3 operator*(const Mat3& a, const Mat3& b);
Vec4 operator*(const Mat4& a, Vec4 v);
Vec3 operator*(const Mat3& a, Vec3 v);

// a * (p, 1) without the division by w: for affine transforms.
Vec3 transform_point(const Mat4& a, Vec3 p);
// The upper-left 3x3 block.
Mat3 linear_part(const Mat4& a);
Mat3 transpose(const Mat3& a);
double determinant(const Mat3& a);
// Throws Error when |det| is below 1e-300 or not finite.
Mat3 inverse(const Mat3& a);
// inverse(transpose(linear_part(a))): maps normals under the transform a.
Mat3 normal_matrix(const Mat4& a);
bool is_finite(const Mat4& a);

}  // namespace quartic::render3d
