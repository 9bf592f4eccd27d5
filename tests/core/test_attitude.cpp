// SPDX-License-Identifier: BSD-3-Clause
// The exact attitude of a torque-free body (core/attitude.hpp, Landau & Lifshitz §37)
// against its own invariants, an RK4 integration of Euler's equations with the
// orientation quaternion, and the mpmath table in tests/data/attitude
// (make_attitude_table.py: Euler's equations and dq/dt = ½ q ⊗ (0, ω) at 30 digits with
// mpmath.odefun, no Euler angles, no series).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "accuracy.hpp"
#include "core/attitude.hpp"
#include "core/error.hpp"
#include "reference_table.hpp"

using quartic::core::AttitudeTrajectory;
using quartic::core::Branch;
using quartic::core::DomainError;
using quartic::core::Matrix3;
using quartic::core::Quaternion;
using quartic::core::TorqueFreeAttitude;
using quartic::core::Vec3;
using quartic::test::WorstError;

namespace {

double norm(const Vec3& v) { return std::hypot(v[0], v[1], v[2]); }

struct Body {
    std::string name;
    Vec3 I{}, w{};
};

// I = (8, 5, 3) has the scalings y = (ω1, -ω2/2, ω3/2) (eq:asym_euler, exact in binary):
// y1 = 0.6, y2 = 0.5 and y3 from C1/C3 = ratio. ratio > 1: the polhode circles axis 1.
Body near_separatrix(const std::string& name, double ratio) {
    const double y1 = 0.6, y2 = 0.5;
    const double y3 = std::sqrt((y1 * y1 + y2 * y2) / ratio - y2 * y2);
    return {name, {8, 5, 3}, {y1, -2 * y2, 2 * y3}};
}

// Bodies of both branches, far from and near the separatrix, moments in the user's order
// (sorted, unsorted, and a reflection of the principal frame).
std::vector<Body> branch_bodies() {
    return {{"generic C1>C3", {3, 2, 1}, {1, 0.5, -0.7}},
            {"generic unordered", {1, 5, 2.5}, {0.3, -1.2, 0.8}},
            {"C3>C1", {8, 5, 3}, {0.1, 0.4, 1.2}},
            {"C3>C1 reflected", {5, 8, 3}, {0.4, 0.1, 1.2}},
            near_separatrix("C1>C3 1e-3", 1 + 1e-3),
            near_separatrix("C3>C1 1e-3", 1 - 1e-3),
            near_separatrix("C1>C3 1e-6", 1 + 1e-6),
            near_separatrix("C3>C1 1e-6", 1 - 1e-6)};
}

double separatrix_distance(const TorqueFreeAttitude& a) {
    return std::abs(1 - a.body().C3() / a.body().C1());
}

Matrix3 rotation_z(double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    return {Vec3{c, -s, 0}, Vec3{s, c, 0}, Vec3{0, 0, 1}};
}

}  // namespace

TEST_CASE("Rotation helpers: quaternion and matrix agree, small angles resolved", "[attitude]") {
    const Quaternion q{0.3, -0.5, 0.7, 0.2};
    const Matrix3 R = quartic::core::rotation_matrix(q);
    const Matrix3 RtR = quartic::core::multiply(quartic::core::transpose(R), R);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) CHECK(RtR[i][j] == Approx(i == j ? 1.0 : 0.0).margin(1e-15));
    const Quaternion back = quartic::core::quaternion_of(R);
    const double n = std::sqrt(0.09 + 0.25 + 0.49 + 0.04);
    CHECK(back.w == Approx(q.w / n).epsilon(1e-15));
    CHECK(back.x == Approx(q.x / n).epsilon(1e-15));
    CHECK(back.y == Approx(q.y / n).epsilon(1e-15));
    CHECK(back.z == Approx(q.z / n).epsilon(1e-15));
    // A rotation by 1e-9 about Z is seen as 1e-9 (acos would resolve only ~1e-8).
    CHECK(quartic::core::rotation_angle(R, quartic::core::multiply(R, rotation_z(1e-9))) ==
          Approx(1e-9).epsilon(1e-6));
    CHECK(quartic::core::rotation_angle(R, R) == 0.0);
}

TEST_CASE("The inertial angular momentum R(t) I ω(t) stays |L| e_Z over ten periods",
          "[attitude]") {
    // Measured worst: 6.7e-16 relative far from the separatrix, 2.0e-14 at 1e-3 and
    // 5.1e-13 at 1e-6 from it: R is algebraic in L/|L| and orthogonal to 7.8e-16, so what
    // remains is |L(t)| of the spectral ω itself.
    for (const Body& c : branch_bodies()) {
        const TorqueFreeAttitude a(c.I, c.w);
        const double T = a.body().T();
        INFO(c.name << ": reference axis " << a.reference_axis()
                    << ", |1 - C3/C1| = " << separatrix_distance(a) << ", " << a.samples()
                    << " samples, " << a.rate_harmonics().size() << " harmonics");
        // The reference axis is the stable axis the polhode does not circle.
        const int principal_ref = a.body().axes()[a.reference_axis() - 1].principal;
        CHECK(principal_ref == (a.body().branch() == Branch::c1_greater ? 3 : 1));
        WorstError L_err, orth_err;
        const int n = 2000;
        std::vector<double> t(n);
        for (int i = 0; i < n; ++i) t[i] = 10 * T * (i + 0.5 * std::sin(i)) / n;
        std::vector<Matrix3> R(n);
        a.rotations(t, R);
        for (int i = 0; i < n; ++i) {
            const Vec3 w = a.body().omega(t[i]);
            const Vec3 L =
                quartic::core::multiply(R[i], Vec3{c.I[0] * w[0], c.I[1] * w[1], c.I[2] * w[2]});
            const double Ln = a.angular_momentum();
            L_err.update(norm({L[0] / Ln, L[1] / Ln, L[2] / Ln - 1}), "t=" + std::to_string(t[i]));
            const Matrix3 RtR = quartic::core::multiply(quartic::core::transpose(R[i]), R[i]);
            for (int p = 0; p < 3; ++p)
                for (int q = 0; q < 3; ++q) orth_err.update(std::abs(RtR[p][q] - (p == q)), "");
        }
        INFO("L: " << L_err.describe() << "; orthogonality: " << orth_err.describe());
        CHECK(L_err.value < 1e-12);
        CHECK(orth_err.value < 1e-14);
        // det R = +1: a proper rotation (the relabelling (b, c, a) is cyclic).
        const Matrix3& r = R[n / 3];
        const double det = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) -
                           r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
                           r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
        CHECK(det == Approx(1).epsilon(1e-14));
    }
}

TEST_CASE(
    "The precession rate's series reproduces L&L eq. 37.15 and R(0) is the documented "
    "frame",
    "[attitude]") {
    // Measured worst: 2.4e-15 of the mean rate (C3>C1 at 1e-6 from the separatrix).
    for (const Body& c : branch_bodies()) {
        const TorqueFreeAttitude a(c.I, c.w);
        INFO(c.name);
        WorstError err;
        for (int i = 0; i < 300; ++i) {
            const double t = a.rate_period() * (3.7 * i / 300.0 - 1.3);
            err.update(std::abs(a.precession_rate_series(t) - a.precession_rate(t)) / a.mean_rate(),
                       "t=" + std::to_string(t));
        }
        INFO(err.describe());
        CHECK(err.value < 1e-14);
        // φ(0) = 0: the inertial X axis is the line of nodes e_Z × e_a at t = 0, so the
        // reference axis has no inertial X component, and θ from R matches cos θ = L_a/|L|.
        const Matrix3 R0 = a.rotation(0);
        const int ax = a.reference_axis() - 1;
        CHECK(std::abs(a.phi(0)) < 1e-15);
        CHECK(std::abs(R0[0][ax]) < 1e-15);
        CHECK(R0[2][ax] == Approx(c.I[ax] * c.w[ax] / a.angular_momentum()).margin(1e-15));
        CHECK(std::cos(a.euler_angles(0).theta) ==
              Approx(c.I[ax] * c.w[ax] / a.angular_momentum()).margin(1e-15));
        // R = R_Z(φ) R_X(θ) R_Z(ψ) in the body axes relabelled (b, c, a) (L&L §35).
        for (double t : {0.0, 0.37 * a.rate_period(), -2.2 * a.rate_period()}) {
            const quartic::core::EulerAngles e = a.euler_angles(t);
            const double ct = std::cos(e.theta), st = std::sin(e.theta);
            const Matrix3 rx{Vec3{1, 0, 0}, Vec3{0, ct, -st}, Vec3{0, st, ct}};
            const Matrix3 m = quartic::core::multiply(
                rotation_z(e.phi), quartic::core::multiply(rx, rotation_z(e.psi)));
            const int b = (ax + 1) % 3, cc = (ax + 2) % 3;
            Matrix3 R{};
            for (int i = 0; i < 3; ++i) {
                R[i][b] = m[i][0];
                R[i][cc] = m[i][1];
                R[i][ax] = m[i][2];
            }
            CHECK(quartic::core::rotation_angle(R, a.rotation(t)) < 1e-14);
        }
    }
}

TEST_CASE("Exact and RK4 orientations agree to 1e-8 over one period", "[attitude]") {
    // Where |1 - C3/C1| >= 1e-3, RK4 (compensated, the rigid body's default step) over one
    // period at 97 times. Measured worst angle of R_exactᵀ R_rk4: 2.1e-11 (C3>C1); L drift
    // of the RK4 path at most 5.2e-12, | |q| - 1 | at most 1.3e-13.
    for (const Body& c : branch_bodies()) {
        const TorqueFreeAttitude a(c.I, c.w);
        if (separatrix_distance(a) < 1e-3) continue;
        const double T = a.body().T();
        std::vector<double> t;
        for (int i = -8; i <= 88; ++i) t.push_back(T * i / 80.0);
        const double dt = quartic::core::default_rk4_step(c.I, c.w);
        const AttitudeTrajectory rk = quartic::core::rk4_attitude(c.I, c.w, t, dt);
        WorstError angle;
        for (std::size_t i = 0; i < t.size(); ++i)
            angle.update(quartic::core::rotation_angle(
                             a.rotation(t[i]), quartic::core::rotation_matrix(rk.orientation[i])),
                         "t=" + std::to_string(t[i]));
        INFO(c.name << ": dt = " << dt << ", angle " << angle.describe() << ", L drift "
                    << rk.momentum_drift << ", norm drift " << rk.norm_drift);
        CHECK(angle.value < 1e-8);
        CHECK(rk.momentum_drift < 1e-8);
        CHECK(rk.norm_drift < 1e-8);
    }
}

TEST_CASE("RK4 attitude: order four, drift reported, any start quaternion", "[attitude]") {
    const Vec3 I{3, 2, 1}, w{1, 0.5, -0.7};
    const TorqueFreeAttitude a(I, w);
    const double T = a.body().T();
    const std::vector<double> t{T, -0.4 * T};
    // From an arbitrary start q0 the path is R0 R_rel(t), R0 = R(q0): compare with the
    // exact attitude composed the same way, R(q0) R_exact(0)ᵀ R_exact(t).
    const Quaternion q0{0.2, 0.9, -0.3, 0.4};
    const Matrix3 R0 = quartic::core::rotation_matrix(q0);
    const Matrix3 back = quartic::core::multiply(R0, quartic::core::transpose(a.rotation(0)));
    double err[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
        const double dt = T / (200 << k);
        const AttitudeTrajectory rk = quartic::core::rk4_attitude(I, w, q0, t, dt);
        for (std::size_t i = 0; i < t.size(); ++i)
            err[k] = std::max(err[k], quartic::core::rotation_angle(
                                          quartic::core::multiply(back, a.rotation(t[i])),
                                          quartic::core::rotation_matrix(rk.orientation[i])));
        CHECK(rk.momentum_drift > 0);
        CHECK(rk.norm_drift > 0);
    }
    INFO("errors at T/200, T/400: " << err[0] << ", " << err[1]);
    CHECK(err[0] / err[1] == Approx(16).epsilon(0.15));
    CHECK_THROWS_AS(quartic::core::rk4_attitude(I, w, Quaternion{0, 0, 0, 0}, t, 0.01),
                    DomainError);
    CHECK_THROWS_AS(quartic::core::rk4_attitude(I, w, q0, t, 0.0), DomainError);
    CHECK_THROWS_AS(quartic::core::rk4_attitude({3, -2, 1}, w, q0, t, 0.01), DomainError);
}

TEST_CASE("Near the separatrix axis 2's component along L flips sign between plateaus",
          "[attitude]") {
    // |1 - C3/C1| = 1e-6: over two periods, four plateaus where the intermediate axis
    // lies along ±L (|R_Z2| > 0.99), alternating in sign: the Dzhanibekov flip.
    for (double ratio : {1 + 1e-6, 1 - 1e-6}) {
        const Body c = near_separatrix("flip", ratio);
        const TorqueFreeAttitude a(c.I, c.w);
        const double T = a.body().T();
        std::vector<int> plateau_signs;
        int current = 0;
        double extreme = 0;
        const int n = 20000;
        for (int i = 0; i <= n; ++i) {
            const double t = 2 * T * i / n;
            const double along = a.rotation(t)[2][1];  // e_Z · R e_2 = L_2 / |L|
            extreme = std::max(extreme, std::abs(along));
            const int s = along > 0.99 ? 1 : along < -0.99 ? -1 : 0;
            if (s != 0 && s != current && (plateau_signs.empty() || s != plateau_signs.back()))
                plateau_signs.push_back(s);
            if (s != 0 || std::abs(along) < 0.5) current = s;
        }
        INFO("ratio " << ratio << ": T = " << T << ", max |L_2|/|L| = " << extreme);
        // the start (t = 0) is between plateaus: y2 = 0.5 of sqrt(C) = 0.78
        REQUIRE(plateau_signs.size() >= 4);
        for (std::size_t k = 1; k < plateau_signs.size(); ++k)
            CHECK(plateau_signs[k] == -plateau_signs[k - 1]);
        CHECK(extreme > 0.99999);
    }
}

namespace {

// The worst rotation angle between the exact attitude and a table's R_mp(t), which starts
// at the identity (the attitude in our frame is R(0) R_mp(t)); also the worst error of
// ω(t) against the table in units of |ω(0)|, and per case the smallest angle at which
// the same comparison would show the mean rate off by 1e-10 relative (the attitude
// turned by 1e-10 · mean_rate · t more about L).
struct AttitudeErrors {
    WorstError angle, omega;
    double weakest_detection = std::numeric_limits<double>::infinity();
};
AttitudeErrors compare_with_table(const std::string& table) {
    const quartic::test::ReferenceTable tab(table);
    AttitudeErrors e;
    for (const std::string& name : tab.distinct("case")) {
        const auto rows = tab.rows_where("case", name);
        const std::size_t r0 = rows[0];
        const Vec3 w0 = tab.triple(r0, "w1_0", "w2_0", "w3_0");
        const TorqueFreeAttitude a(tab.triple(r0, "I1", "I2", "I3"), w0);
        const Matrix3 R0 = a.rotation(0);
        double case_detection = 0;
        for (std::size_t r : rows) {
            const double t = tab.number(r, "t");
            Matrix3 mp{};
            const char* cols[3][3] = {
                {"r11", "r12", "r13"}, {"r21", "r22", "r23"}, {"r31", "r32", "r33"}};
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) mp[i][j] = tab.number(r, cols[i][j]);
            const Matrix3 reference = quartic::core::multiply(R0, mp);
            const Matrix3 exact = a.rotation(t);
            e.angle.update(quartic::core::rotation_angle(exact, reference),
                           name + " t=" + tab.text(r, "t"));
            const Vec3 w = a.body().omega(t);
            e.omega.update(norm({w[0] - tab.number(r, "w1"), w[1] - tab.number(r, "w2"),
                                 w[2] - tab.number(r, "w3")}) /
                               norm(w0),
                           name);
            const Matrix3 perturbed =
                quartic::core::multiply(rotation_z(1e-10 * a.mean_rate() * t), exact);
            case_detection =
                std::max(case_detection, quartic::core::rotation_angle(perturbed, reference));
        }
        e.weakest_detection = std::min(e.weakest_detection, case_detection);
    }
    return e;
}

}  // namespace

TEST_CASE("The exact attitude agrees with mpmath's integration of the quaternion", "[attitude]") {
    // Measured worst angle of R_exactᵀ R(0) R_mp: 4.1e-14 (near_separatrix_1e-6_C1_gt at
    // t = 2.1 T = 89.2); the tolerance is 1e-12. A mean rate off by 1e-10 relative would
    // show as at least 7.2e-10 in every case.
    constexpr double tol = 1e-12;
    const AttitudeErrors e = compare_with_table("attitude/attitude_mpmath.csv");
    INFO("attitude " << e.angle.describe() << "; omega " << e.omega.describe()
                     << "; a 1e-10 rate error shows as at least " << e.weakest_detection);
    CHECK(e.angle.value < tol);
    // Every case would fail with the mean rate off by 1e-10 relative.
    CHECK(e.weakest_detection > 10 * tol);
}

TEST_CASE("The exact attitude holds 1e-13 rad on the plateau, to 1e-24 of the separatrix",
          "[attitude]") {
    // separatrix_attitude_mpmath.csv (make_separatrix_attitude_table.py): bodies started
    // on the plateau, ω(t) from Jacobi functions and φ by quadrature at 60 digits and
    // more. The spacecraft command's example (1 - C3/C1 = 2e-12, t = 51.46 = T/2) was off
    // by 3.8e-11 rad with the intermediate rate formed as -y_o'/y_e on the plateau.
    constexpr double tol = 1e-13;
    const AttitudeErrors e = compare_with_table("attitude/separatrix_attitude_mpmath.csv");
    INFO("attitude " << e.angle.describe() << "; omega " << e.omega.describe()
                     << "; a 1e-10 rate error shows as at least " << e.weakest_detection);
    CHECK(e.angle.value < tol);
    CHECK(e.omega.value < tol);
    CHECK(e.weakest_detection > 10 * tol);
}

TEST_CASE("Symmetric tops and steady spins precess uniformly, the separatrix is refused",
          "[attitude]") {
    SECTION("symmetric top: reference on the symmetric axis, dφ/dt = |L|/I⊥ (L&L §33)") {
        const Vec3 I{2, 2, 1}, w{0.3, -0.4, 1.5};
        const TorqueFreeAttitude a(I, w);
        CHECK(a.reference_axis() == 3);
        CHECK(a.rate_harmonics().empty());
        CHECK(a.mean_rate() == Approx(a.angular_momentum() / 2).epsilon(1e-15));
        const double T = a.body().T();
        const std::vector<double> t{0.3 * T, 1.7 * T};
        const AttitudeTrajectory rk =
            quartic::core::rk4_attitude(I, w, t, quartic::core::default_rk4_step(I, w));
        for (std::size_t i = 0; i < t.size(); ++i)
            CHECK(quartic::core::rotation_angle(
                      a.rotation(t[i]), quartic::core::rotation_matrix(rk.orientation[i])) < 1e-8);
    }
    SECTION("steady spin about a principal axis: a rotation by |ω| t about L") {
        for (const Vec3 w : {Vec3{0, 1.5, 0}, Vec3{0.7, 0, 0}, Vec3{0, 0, -2}}) {
            const TorqueFreeAttitude a({8, 5, 3}, w);
            CHECK(a.mean_rate() == Approx(norm(w)).epsilon(1e-15));
            const double t = 3.3;
            const Matrix3 expected =
                quartic::core::multiply(rotation_z(norm(w) * t), a.rotation(0));
            CHECK(quartic::core::rotation_angle(a.rotation(t), expected) < 1e-14);
        }
    }
    SECTION("a body at rest is refused") {
        CHECK_THROWS_AS(TorqueFreeAttitude({8, 5, 3}, {0, 0, 0}), DomainError);
    }
}

TEST_CASE("On the separatrix C1 = C3 the closed form holds L on Z and matches RK4", "[attitude]") {
    // y = (0.6, 0.8, 0.6) in the exact scalings of (8, 5, 3): C1 = C3 = 1; once as given,
    // once with the frame reflected. RK4 over |t| <= 12: the one flip is at
    // t = -asinh(4/3) = -1.10, after which L approaches axis 2 like sech(t). Measured worst: L 4.4e-16, RK4 angle
    // 2.7e-15 at the default step; the closed-form rate against eq. 37.15 1.8e-9, the
    // central difference's own h² error.
    for (const Body& c : {Body{"separatrix", {8, 5, 3}, {0.6, -1.6, 1.2}},
                          Body{"separatrix reflected", {5, 8, 3}, {-1.6, 0.6, 1.2}}}) {
        const TorqueFreeAttitude a(c.I, c.w);
        REQUIRE(a.body().branch() == Branch::separatrix);
        CHECK(a.rate_period() == 0);
        CHECK(a.mean_rate() == Approx(a.angular_momentum() / 5).epsilon(1e-15));  // |L|/I2
        std::vector<double> t;
        for (int i = -60; i <= 60; ++i) t.push_back(0.2 * i + 0.01 * std::sin(i));
        WorstError L_err, rate_err;
        for (double s : t) {
            const Vec3 w = a.body().omega(s);
            const Vec3 L = quartic::core::multiply(
                a.rotation(s), Vec3{c.I[0] * w[0], c.I[1] * w[1], c.I[2] * w[2]});
            const double Ln = a.angular_momentum();
            L_err.update(norm({L[0] / Ln, L[1] / Ln, L[2] / Ln - 1}), "t=" + std::to_string(s));
            // dφ/dt of the closed form against eq. 37.15, by a central difference
            const double h = 1e-4;
            rate_err.update(
                std::abs((a.phi(s + h) - a.phi(s - h)) / (2 * h) - a.precession_rate(s)) /
                    a.mean_rate(),
                "t=" + std::to_string(s));
        }
        const AttitudeTrajectory rk =
            quartic::core::rk4_attitude(c.I, c.w, t, quartic::core::default_rk4_step(c.I, c.w));
        WorstError angle;
        for (std::size_t i = 0; i < t.size(); ++i)
            angle.update(quartic::core::rotation_angle(
                             a.rotation(t[i]), quartic::core::rotation_matrix(rk.orientation[i])),
                         "t=" + std::to_string(t[i]));
        INFO(c.name << ": L " << L_err.describe() << "; rate " << rate_err.describe() << "; RK4 "
                    << angle.describe());
        CHECK(L_err.value < 1e-12);
        CHECK(rate_err.value < 1e-8);  // the difference quotient's own h² error
        CHECK(angle.value < 1e-8);
    }
}

TEST_CASE("Moments and rates far from one: the attitude rescales exactly", "[attitude]") {
    // Moments times 2^300 and ω times 2^-200 is the same motion at times t 2^200; nothing
    // overflows in I² ω² or underflows. Measured: bit for bit the same rotations.
    const Vec3 I{3, 2, 1}, w{1, 0.5, -0.7};
    const TorqueFreeAttitude a(I, w);
    const double si = std::ldexp(1.0, 300), sw = std::ldexp(1.0, -200);
    const TorqueFreeAttitude big({I[0] * si, I[1] * si, I[2] * si},
                                 {w[0] * sw, w[1] * sw, w[2] * sw});
    CHECK(big.mean_rate() == Approx(a.mean_rate() * sw).epsilon(1e-15));
    for (double t : {0.0, 1.3, -4.2, 25.0})
        CHECK(quartic::core::rotation_angle(a.rotation(t), big.rotation(t / sw)) < 1e-14);
    const std::vector<double> times{3.0 / sw};
    const AttitudeTrajectory rk = quartic::core::rk4_attitude(
        {I[0] * si, I[1] * si, I[2] * si}, {w[0] * sw, w[1] * sw, w[2] * sw}, times,
        quartic::core::default_rk4_step(I, w) / sw);
    CHECK(quartic::core::rotation_angle(a.rotation(3.0),
                                        quartic::core::rotation_matrix(rk.orientation[0])) < 1e-9);
    CHECK(std::isfinite(rk.momentum_drift));
}

TEST_CASE("largest_rate is the largest |ω(t)| of the spectral motion", "[attitude][step]") {
    // Against a dense sampling of the series' ω(t) over one period (the sampled maximum
    // lies below the true one by at most the curvature over a step).
    for (const auto& [I, w] :
         std::vector<std::pair<Vec3, Vec3>>{{{3, 2, 1}, {1, 0.1, 0.1}},
                                            {{3, 2, 1}, {0.1, 1, 0.2}},
                                            {{8, 5, 3}, {0.05, 1, 0.05}},
                                            {{1.000001, 1, 0.999999}, {1, 0.1, 0.1}},
                                            {{2, 2, 1}, {1, 0.1, 0.1}},
                                            {{3e-46, 2e-46, 1.5e-46}, {1e20, -3e19, 2e19}}}) {
        const quartic::core::TorqueFreeBody body(I, w);
        double sampled = 0;
        for (int j = 0; j <= 20000; ++j) {
            const Vec3 v = body.omega(body.T() * j / 20000);
            sampled = std::max(sampled, std::hypot(v[0], v[1], v[2]));
        }
        const double got = quartic::core::largest_rate(I, w);
        INFO(I[0] << " " << I[1] << " " << I[2] << ": " << got << " vs " << sampled);
        CHECK(got >= sampled * (1 - 1e-12));
        CHECK(got <= sampled * (1 + 1e-7));
    }
}

TEST_CASE("The default attitude step keeps symmetric tops within 1e-9 rad", "[attitude][step]") {
    // The body's step alone (calibrated on ω) left R off by 1.6e-6 and 0.03 rad here: the
    // body turns many times per period of ω.
    for (const auto& [I, w] : std::vector<std::pair<Vec3, Vec3>>{{{2, 2, 1}, {1, 0.1, 0.1}},
                                                                 {{1, 1, 1e-300}, {1, 0.1, 0.1}}}) {
        const TorqueFreeAttitude exact(I, w);
        const double T = exact.body().T();
        const double dt = quartic::core::default_attitude_step(I, w, T, T);
        std::vector<double> t;
        for (int j = 0; j <= 64; ++j) t.push_back(T * j / 64);
        const AttitudeTrajectory rk = quartic::core::rk4_attitude(I, w, t, dt);
        double worst = 0;
        for (std::size_t k = 0; k < t.size(); ++k)
            worst = std::max(worst, quartic::core::rotation_angle(
                                        exact.rotation(t[k]),
                                        quartic::core::rotation_matrix(rk.orientation[k])));
        INFO("dt " << dt << ": " << worst);
        CHECK(worst < 1e-9);
    }
}
