// SPDX-License-Identifier: BSD-3-Clause
// Bodies from shapes (core/shapes.hpp) against closed forms and against an independent
// numerical integration: each returned solid is triangulated from its placement and
// dimensions, and its volume, first and second moments come from the divergence theorem
// over the closed triangle mesh (no moment formula involved):
//   V = ∮ x n_x dS,  ∫ x_k dV = ∮ x_k²/2 n_k dS,  ∫ x_k² dV = ∮ x_k³/3 n_k dS,
//   ∫ x_i x_j dV = ∮ x_i² x_j/2 n_i dS,
// each surface integral by a triangle rule exact for cubics (vertices 3/60, edge
// midpoints 8/60, centroid 27/60), so a box is integrated exactly and a cylinder (a
// regular n-gon prism) up to its tessellation error, an even series in 1/n that
// Richardson extrapolation over n, 2n, 4n removes to O(n⁻⁶).
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/rigid_body.hpp"
#include "core/shapes.hpp"

using quartic::core::BoxSpec;
using quartic::core::CylinderSpec;
using quartic::core::DomainError;
using quartic::core::PanelSpec;
using quartic::core::ShapeBody;
using quartic::core::Solid;
using quartic::core::SolidKind;
using quartic::core::Vec3;

namespace {

// ---- a closed triangle mesh and its moments by the divergence theorem ----

using Triangle = std::array<Vec3, 3>;  // counter-clockwise seen from outside

Vec3 axis_vector(int k, double length) {
    Vec3 v{};
    v[k] = length;
    return v;
}
Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// Twelve triangles: on the face x_k = c_k ± e_k/2 the two in-face axes i = k+1, j = k+2
// (cyclic) satisfy e_i × e_j = e_k, which orients the + face outward; the - face is
// reversed.
std::vector<Triangle> box_mesh(const Vec3& centre, const Vec3& size) {
    std::vector<Triangle> mesh;
    for (int k = 0; k < 3; ++k) {
        const int i = (k + 1) % 3, j = (k + 2) % 3;
        for (int s : {-1, 1}) {
            const auto corner = [&](int u, int v) {
                Vec3 p = centre;
                p[k] += s * size[k] / 2;
                p[i] += u * size[i] / 2;
                p[j] += v * size[j] / 2;
                return p;
            };
            Triangle t1{corner(-1, -1), corner(1, -1), corner(1, 1)};
            Triangle t2{corner(-1, -1), corner(1, 1), corner(-1, 1)};
            if (s < 0) {
                std::swap(t1[1], t1[2]);
                std::swap(t2[1], t2[2]);
            }
            mesh.push_back(t1);
            mesh.push_back(t2);
        }
    }
    return mesh;
}

// A regular n-gon prism inscribed in the cylinder: side quads as two triangles, caps as
// fans from the cap centres.
std::vector<Triangle> cylinder_mesh(const Vec3& centre, double radius, double length, int axis,
                                    int n) {
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;
    const auto rim = [&](int m, int side) {
        const double a = 2 * std::numbers::pi * (m % n) / n;
        Vec3 p = centre;
        p[i] += radius * std::cos(a);
        p[j] += radius * std::sin(a);
        p[axis] += side * length / 2;
        return p;
    };
    const Vec3 top = add(centre, axis_vector(axis, length / 2));
    const Vec3 bottom = sub(centre, axis_vector(axis, length / 2));
    std::vector<Triangle> mesh;
    for (int m = 0; m < n; ++m) {
        mesh.push_back({rim(m, -1), rim(m + 1, -1), rim(m + 1, 1)});
        mesh.push_back({rim(m, -1), rim(m + 1, 1), rim(m, 1)});
        mesh.push_back({top, rim(m, 1), rim(m + 1, 1)});
        mesh.push_back({bottom, rim(m + 1, -1), rim(m, -1)});
    }
    return mesh;
}

struct VolumeMoments {
    double volume = 0;
    Vec3 first{};                                   // ∫ x_k dV
    std::array<std::array<double, 3>, 3> second{};  // ∫ x_i x_j dV
};

// The divergence theorem over the mesh: ∫_V ∂_i F dV = ∮ F n_i dS with F = x_i, x_i²/2,
// x_i³/3, x_i² x_j/2. Per triangle, n dS integrates to N = ½ (b - a) × (c - a) times the
// average of F by the cubic rule.
VolumeMoments mesh_moments(const std::vector<Triangle>& mesh) {
    VolumeMoments out;
    for (const Triangle& t : mesh) {
        const Vec3 N = cross(sub(t[1], t[0]), sub(t[2], t[0]));
        std::array<Vec3, 7> p;
        std::array<double, 7> w;
        for (int v = 0; v < 3; ++v) {
            p[v] = t[v];
            w[v] = 3.0 / 60;
            const Triangle& q = t;
            p[3 + v] = {(q[v][0] + q[(v + 1) % 3][0]) / 2, (q[v][1] + q[(v + 1) % 3][1]) / 2,
                        (q[v][2] + q[(v + 1) % 3][2]) / 2};
            w[3 + v] = 8.0 / 60;
        }
        p[6] = {(t[0][0] + t[1][0] + t[2][0]) / 3, (t[0][1] + t[1][1] + t[2][1]) / 3,
                (t[0][2] + t[1][2] + t[2][2]) / 3};
        w[6] = 27.0 / 60;
        for (int q = 0; q < 7; ++q) {
            const Vec3& x = p[q];
            const double wq = w[q] / 2;  // N is twice the area vector
            out.volume += wq * x[0] * N[0];
            for (int a = 0; a < 3; ++a) {
                out.first[a] += wq * x[a] * x[a] / 2 * N[a];
                out.second[a][a] += wq * x[a] * x[a] * x[a] / 3 * N[a];
                for (int b = 0; b < 3; ++b)
                    if (b != a) out.second[a][b] += wq * x[a] * x[a] * x[b] / 2 * N[a] / 2;
            }
        }
    }
    // ∫ x_a x_b dV was accumulated from both ∮ x_a² x_b/2 n_a and ∮ x_b² x_a/2 n_b, each
    // halved: their mean.
    for (int a = 0; a < 3; ++a)
        for (int b = a + 1; b < 3; ++b) {
            const double m = out.second[a][b] + out.second[b][a];
            out.second[a][b] = out.second[b][a] = m;
        }
    return out;
}

// The inertia tensor about the origin and the first moment of mass of the body's solids,
// each solid a uniform mesh of its own mass (density m / mesh volume).
struct MeshInertia {
    std::array<std::array<double, 3>, 3> tensor{};
    Vec3 mass_moment{};
    double mass = 0;
};
MeshInertia mesh_inertia(const ShapeBody& body, int sides) {
    MeshInertia out;
    for (const Solid& s : body.solids) {
        const std::vector<Triangle> mesh =
            s.kind == SolidKind::box ? box_mesh(s.centre, s.size)
                                     : cylinder_mesh(s.centre, s.radius, s.length, s.axis, sides);
        const VolumeMoments vm = mesh_moments(mesh);
        const double rho = s.mass / vm.volume;
        const double trace = vm.second[0][0] + vm.second[1][1] + vm.second[2][2];
        out.mass += s.mass;
        for (int a = 0; a < 3; ++a) {
            out.mass_moment[a] += rho * vm.first[a];
            for (int b = 0; b < 3; ++b)
                out.tensor[a][b] += rho * ((a == b ? trace : 0.0) - vm.second[a][b]);
        }
    }
    return out;
}

// Richardson over n, 2n, 4n for a quantity with an even error series in 1/n.
double richardson(double f1, double f2, double f4) {
    const double r12 = (4 * f2 - f1) / 3, r24 = (4 * f4 - f2) / 3;
    return (16 * r24 - r12) / 15;
}

double max_abs(const Vec3& v) { return std::max({std::abs(v[0]), std::abs(v[1]), std::abs(v[2])}); }

// Worst relative difference of the mesh tensor from diag(inertia) (off-diagonal terms
// relative to the largest moment), and of the centre of mass from the origin relative to
// the body's extent.
struct MeshCheck {
    double moments = 0, products = 0, centre = 0;
};
MeshCheck compare(const ShapeBody& b, const std::array<std::array<double, 3>, 3>& tensor,
                  const Vec3& mass_moment, double extent) {
    MeshCheck c;
    const double scale = max_abs(b.inertia);
    for (int a = 0; a < 3; ++a) {
        c.moments = std::max(c.moments, std::abs(tensor[a][a] - b.inertia[a]) / b.inertia[a]);
        for (int k = 0; k < 3; ++k)
            if (k != a) c.products = std::max(c.products, std::abs(tensor[a][k]) / scale);
        c.centre = std::max(c.centre, std::abs(mass_moment[a]) / (b.mass * extent));
    }
    return c;
}

// The cylinder error check: the raw tessellation at 4n sides within a bound of the
// leading term (2π/n)²/6 relative, and the Richardson value to `tol`.
MeshCheck compare_extrapolated(const ShapeBody& b, int n, double extent) {
    const MeshInertia m1 = mesh_inertia(b, n), m2 = mesh_inertia(b, 2 * n),
                      m4 = mesh_inertia(b, 4 * n);
    std::array<std::array<double, 3>, 3> tensor{};
    Vec3 moment{};
    for (int a = 0; a < 3; ++a) {
        moment[a] = richardson(m1.mass_moment[a], m2.mass_moment[a], m4.mass_moment[a]);
        for (int k = 0; k < 3; ++k)
            tensor[a][k] = richardson(m1.tensor[a][k], m2.tensor[a][k], m4.tensor[a][k]);
    }
    return compare(b, tensor, moment, extent);
}

double extent_of(const ShapeBody& b) {
    double e = 0;
    for (const Solid& s : b.solids) e = std::max(e, max_abs(s.centre) + max_abs(s.size));
    return e;
}

}  // namespace

TEST_CASE("The mesh integrator: a unit cube and a unit-radius cylinder", "[shapes]") {
    const VolumeMoments cube = mesh_moments(box_mesh({0.5, 0.5, 0.5}, {1, 1, 1}));
    CHECK(cube.volume == Approx(1).epsilon(1e-15));
    CHECK(cube.first[1] == Approx(0.5).epsilon(1e-15));
    CHECK(cube.second[0][0] == Approx(1.0 / 3).epsilon(1e-15));  // ∫0^1 x² dx
    CHECK(cube.second[0][2] == Approx(0.25).epsilon(1e-15));     // ∫ x z
    // The hexagonal prism of circumradius 1, height 1: area 3√3/2 exactly.
    const VolumeMoments hex = mesh_moments(cylinder_mesh({0, 0, 0}, 1, 1, 2, 6));
    CHECK(hex.volume == Approx(3 * std::sqrt(3.0) / 2).epsilon(1e-15));
    CHECK(std::abs(hex.first[0]) < 1e-15);
}

TEST_CASE("A box: m(b² + c²)/12 and cyclically, exact on its mesh", "[shapes]") {
    // Measured worst: 2.2e-16 against the closed form, 4.4e-16 against the mesh.
    const ShapeBody b = quartic::core::box_body(2.5, 0.3, 1.1, 0.7);
    CHECK(b.mass == 2.5);
    REQUIRE(b.solids.size() == 1);
    CHECK(b.solids[0].kind == SolidKind::box);
    CHECK(b.inertia[0] == Approx(2.5 * (1.1 * 1.1 + 0.7 * 0.7) / 12).epsilon(1e-15));
    CHECK(b.inertia[1] == Approx(2.5 * (0.7 * 0.7 + 0.3 * 0.3) / 12).epsilon(1e-15));
    CHECK(b.inertia[2] == Approx(2.5 * (0.3 * 0.3 + 1.1 * 1.1) / 12).epsilon(1e-15));
    CHECK(!b.symmetric_top());
    const MeshInertia m = mesh_inertia(b, 0);
    const MeshCheck c = compare(b, m.tensor, m.mass_moment, extent_of(b));
    INFO("moments " << c.moments << ", products " << c.products << ", centre " << c.centre);
    CHECK(c.moments < 1e-12);
    CHECK(c.products < 1e-14);
    CHECK(c.centre < 1e-15);
    // A square box is a symmetric top, reported as such.
    CHECK(quartic::core::box_body(1, 2, 2, 3).symmetric_top());
}

TEST_CASE("A T-handle: cylinders, combined centre of mass and parallel axes", "[shapes]") {
    // Dzhanibekov's wing nut, roughly: a heavy handle and a lighter shaft.
    const CylinderSpec handle{0.2, 0.01, 0.08}, shaft{0.1, 0.006, 0.05};
    const ShapeBody b = quartic::core::t_handle(handle, shaft);
    REQUIRE(b.solids.size() == 2);
    const Solid& h = b.solids[0];
    const Solid& s = b.solids[1];
    CHECK(h.name == "handle");
    CHECK(s.name == "shaft");
    CHECK(h.axis == 0);
    CHECK(s.axis == 2);
    // The shaft's centre sits r_h + ℓ_s/2 above the handle's axis; the centre of mass
    // divides that in the ratio of the masses.
    const double z = handle.radius + shaft.length / 2;
    CHECK(s.centre[2] - h.centre[2] == Approx(z).epsilon(1e-15));
    CHECK(h.mass * h.centre[2] + s.mass * s.centre[2] == Approx(0).margin(1e-17));
    CHECK(s.size[0] == Approx(2 * shaft.radius));
    CHECK(h.size[0] == Approx(handle.length));
    // Closed forms: cylinders m r²/2 and m(3r² + ℓ²)/12; the two-body parallel-axis term
    // is μ z² with the reduced mass μ = m_h m_s/(m_h + m_s).
    const double mu = handle.mass * shaft.mass / (handle.mass + shaft.mass);
    const auto axial = [](const CylinderSpec& c) { return c.mass * c.radius * c.radius / 2; };
    const auto transverse = [](const CylinderSpec& c) {
        return c.mass * (3 * c.radius * c.radius + c.length * c.length) / 12;
    };
    CHECK(b.inertia[0] == Approx(axial(handle) + transverse(shaft) + mu * z * z).epsilon(1e-14));
    CHECK(b.inertia[1] ==
          Approx(transverse(handle) + transverse(shaft) + mu * z * z).epsilon(1e-14));
    CHECK(b.inertia[2] == Approx(transverse(handle) + axial(shaft)).epsilon(1e-14));
    // Against the meshes of the placed solids. Measured: raw, 4n = 512 sides, 2.4e-6 of the
    // moments (the bound is the leading relative error of an n-gon's area, (2π/4n)²/6 =
    // 2.5e-5); Richardson over 128, 256, 512 sides 5.9e-14, about its O(n⁻⁶) residual
    // (larger n gain nothing: 3.8e-13 from 256 sides, 5.2e-13 from 512, rounding in the
    // mesh sums).
    const int n = 128;
    const MeshInertia raw = mesh_inertia(b, 4 * n);
    const MeshCheck r = compare(b, raw.tensor, raw.mass_moment, extent_of(b));
    const double bound = std::pow(2 * std::numbers::pi / (4 * n), 2) / 6;
    const MeshCheck c = compare_extrapolated(b, n, extent_of(b));
    INFO("raw " << r.moments << " (bound " << bound << "); Richardson: moments " << c.moments
                << ", products " << c.products << ", centre " << c.centre);
    CHECK(r.moments < bound);
    CHECK(c.moments < 1e-12);
    CHECK(c.products < 1e-13);
    CHECK(c.centre < 1e-12);
    // Distinct moments: a free body whose Dzhanibekov period exists.
    CHECK(!b.symmetric_top());
    const quartic::core::TorqueFreeBody body(b.inertia, {0.01, 5, 0.01});
    CHECK(std::isfinite(body.T()));
}

TEST_CASE("A spacecraft: a bus and two thin panels at ±offset", "[shapes]") {
    const BoxSpec bus{500, {1.2, 1.5, 1.8}};
    const PanelSpec panels{20, 1.0, 4.0, 0.03, 3.0, 1};
    const ShapeBody b = quartic::core::spacecraft_body(bus, panels);
    REQUIRE(b.solids.size() == 3);
    CHECK(b.mass == 540);
    CHECK(b.solids[1].centre[1] == -3.0);
    CHECK(b.solids[2].centre[1] == 3.0);
    CHECK(b.solids[1].size[0] == 1.0);   // width along x
    CHECK(b.solids[1].size[1] == 4.0);   // length along y
    CHECK(b.solids[1].size[2] == 0.03);  // thickness along z
    const auto box = [](double m, double p, double q) { return m * (p * p + q * q) / 12; };
    const double m = panels.mass, d = panels.offset;
    CHECK(b.inertia[0] ==
          Approx(box(500, 1.5, 1.8) + 2 * (box(m, 4.0, 0.03) + m * d * d)).epsilon(1e-15));
    CHECK(b.inertia[1] == Approx(box(500, 1.8, 1.2) + 2 * box(m, 0.03, 1.0)).epsilon(1e-15));
    CHECK(b.inertia[2] ==
          Approx(box(500, 1.2, 1.5) + 2 * (box(m, 1.0, 4.0) + m * d * d)).epsilon(1e-15));
    const MeshInertia mesh = mesh_inertia(b, 0);
    const MeshCheck c = compare(b, mesh.tensor, mesh.mass_moment, extent_of(b));
    INFO("moments " << c.moments << ", products " << c.products << ", centre " << c.centre);
    CHECK(c.moments < 1e-12);
    CHECK(c.products < 1e-14);
    CHECK(c.centre < 1e-15);
    SECTION("panels along another axis follow the cyclic rule") {
        const ShapeBody z = quartic::core::spacecraft_body(bus, {20, 1.0, 4.0, 0.03, 3.0, 2});
        CHECK(z.solids[2].centre[2] == 3.0);
        CHECK(z.solids[2].size[2] == 4.0);   // length along z
        CHECK(z.solids[2].size[1] == 1.0);   // width along (2 + 2) mod 3 = y
        CHECK(z.solids[2].size[0] == 0.03);  // thickness along x
        const MeshInertia mz = mesh_inertia(z, 0);
        CHECK(compare(z, mz.tensor, mz.mass_moment, extent_of(z)).moments < 1e-12);
    }
}

TEST_CASE("Shapes refuse non-positive or non-finite dimensions and masses, naming them",
          "[shapes]") {
    const double bad[] = {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(),
                          std::numeric_limits<double>::infinity()};
    for (double x : bad) {
        CHECK_THROWS_WITH(quartic::core::box_body(x, 1, 1, 1), Catch::Contains("the mass"));
        CHECK_THROWS_WITH(quartic::core::box_body(1, 1, x, 1), Catch::Contains("edge b"));
        CHECK_THROWS_AS(quartic::core::box_body(1, 1, 1, x), DomainError);
        CHECK_THROWS_WITH(quartic::core::t_handle({1, x, 1}, {1, 0.1, 1}),
                          Catch::Contains("handle radius"));
        CHECK_THROWS_WITH(quartic::core::t_handle({1, 0.2, 1}, {1, 0.1, x}),
                          Catch::Contains("shaft length"));
        CHECK_THROWS_WITH(quartic::core::t_handle({1, 0.2, 1}, {x, 0.1, 1}),
                          Catch::Contains("shaft mass"));
        CHECK_THROWS_WITH(quartic::core::spacecraft_body({1, {1, x, 1}}, {1, 1, 1, 0.1, 5}),
                          Catch::Contains("bus edge along y"));
        CHECK_THROWS_WITH(quartic::core::spacecraft_body({1, {1, 1, 1}}, {1, 1, 1, x, 5}),
                          Catch::Contains("panel thickness"));
        CHECK_THROWS_WITH(quartic::core::spacecraft_body({1, {1, 1, 1}}, {1, 1, 1, 0.1, x}),
                          Catch::Contains("panel offset"));
    }
    CHECK_THROWS_WITH(quartic::core::box_body(1, 1, -2, 1), Catch::Contains("got -2"));
    CHECK_THROWS_WITH(quartic::core::spacecraft_body({1, {1, 1, 1}}, {1, 1, 1, 0.1, 0.9}),
                      Catch::Contains("inside the bus"));
    CHECK_THROWS_WITH(quartic::core::spacecraft_body({1, {1, 1, 1}}, {1, 1, 1, 0.1, 2, 3}),
                      Catch::Contains("panel axis"));
    CHECK_THROWS_WITH(quartic::core::t_handle({1, 0.2, 0.1}, {1, 0.1, 1}),
                      Catch::Contains("shaft diameter 0.2"));
}
