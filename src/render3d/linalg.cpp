// SPDX-License-Identifier: BSD-3-Clause
#include "render3d/linalg.hpp"

#include "render3d/error.hpp"

namespace quartic::render3d {

Mat4 operator*(const Mat4& a, const Mat4& b) {
    Mat4 r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            double s = 0;
            for (int k = 0; k < 4; ++k) s += a(i, k) * b(k, j);
            r(i, j) = s;
        }
    return r;
}

Mat3 operator*(const Mat3& a, const Mat3& b) {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            double s = 0;
            for (int k = 0; k < 3; ++k) s += a(i, k) * b(k, j);
            r(i, j) = s;
        }
    return r;
}

Vec4 operator*(const Mat4& a, Vec4 v) {
    double in[4] = {v.x, v.y, v.z, v.w}, out[4];
    for (int i = 0; i < 4; ++i)
        out[i] = a(i, 0) * in[0] + a(i, 1) * in[1] + a(i, 2) * in[2] + a(i, 3) * in[3];
    return {out[0], out[1], out[2], out[3]};
}

Vec3 operator*(const Mat3& a, Vec3 v) {
    return {a(0, 0) * v.x + a(0, 1) * v.y + a(0, 2) * v.z,
            a(1, 0) * v.x + a(1, 1) * v.y + a(1, 2) * v.z,
            a(2, 0) * v.x + a(2, 1) * v.y + a(2, 2) * v.z};
}

Vec3 transform_point(const Mat4& a, Vec3 p) {
    Vec4 r = a * Vec4{p.x, p.y, p.z, 1.0};
    return {r.x, r.y, r.z};
}

Mat3 linear_part(const Mat4& a) {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r(i, j) = a(i, j);
    return r;
}

Mat3 transpose(const Mat3& a) {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r(i, j) = a(j, i);
    return r;
}

double determinant(const Mat3& a) {
    return a(0, 0) * (a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1)) -
           a(0, 1) * (a(1, 0) * a(2, 2) - a(1, 2) * a(2, 0)) +
           a(0, 2) * (a(1, 0) * a(2, 1) - a(1, 1) * a(2, 0));
}

// The adjugate over the determinant.
Mat3 inverse(const Mat3& a) {
    double det = determinant(a);
    if (!std::isfinite(det) || std::abs(det) < 1e-300)
        throw Error("render3d::inverse: singular matrix (determinant " + std::to_string(det) + ")");
    Mat3 r;
    r(0, 0) = (a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1)) / det;
    r(0, 1) = (a(0, 2) * a(2, 1) - a(0, 1) * a(2, 2)) / det;
    r(0, 2) = (a(0, 1) * a(1, 2) - a(0, 2) * a(1, 1)) / det;
    r(1, 0) = (a(1, 2) * a(2, 0) - a(1, 0) * a(2, 2)) / det;
    r(1, 1) = (a(0, 0) * a(2, 2) - a(0, 2) * a(2, 0)) / det;
    r(1, 2) = (a(0, 2) * a(1, 0) - a(0, 0) * a(1, 2)) / det;
    r(2, 0) = (a(1, 0) * a(2, 1) - a(1, 1) * a(2, 0)) / det;
    r(2, 1) = (a(0, 1) * a(2, 0) - a(0, 0) * a(2, 1)) / det;
    r(2, 2) = (a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0)) / det;
    return r;
}

Mat3 normal_matrix(const Mat4& a) { return transpose(inverse(linear_part(a))); }

bool is_finite(const Mat4& a) {
    for (double v : a.m)
        if (!std::isfinite(v)) return false;
    return true;
}

}  // namespace quartic::render3d
