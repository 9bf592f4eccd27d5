// SPDX-License-Identifier: BSD-3-Clause
// Polhodes (core/polhode.hpp) against references the code did not produce: the
// intersection of the sphere |L| = 1 with the energy ellipsoid Σ L_i²/I_i = 2E (each point
// checked on both), the period 4K(k)/√Cmax from Boost's ellint_1 with C1, C3 from eq:C1C3,
// and the whole curve against the Jacobi closed form of Euler's equations (Boost's
// jacobi_elliptic; Landau & Lifshitz §37): y = (√C1 dn, √C3 sn, √C3 cn)(√C1 t, √(C3/C1))
// for C1 > C3, y = (√C1 cn, √C1 sn, √C3 dn)(√C3 t, √(C1/C3)) for C3 > C1, y the scaled
// rates of eq:asym_euler.
#include <catch2/catch.hpp>

#include <boost/math/special_functions/ellint_1.hpp>
#include <boost/math/special_functions/jacobi_elliptic.hpp>

#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "core/polhode.hpp"
#include "core/spacecraft_setup.hpp"
#include "accuracy.hpp"
#include "reference_table.hpp"

using namespace quartic::core;
using quartic::test::ReferenceTable;
using quartic::test::WorstError;

namespace {

// eq:C1C3 with |L| = 1 and E = (1 + δ)/(2 I2).
struct Invariants {
    double C1, C3, E;
};
Invariants invariants(const Vec3& I, double delta) {
    const double E = (1 + delta) / (2 * I[1]);
    const double p = I[0] * I[1] * I[2];
    return {(I[0] - I[1]) / p * (1 - 2 * E * I[2]), (I[1] - I[2]) / p * (2 * E * I[0] - 1), E};
}

double sphere_gap(const Vec3& L) { return std::abs(L[0] * L[0] + L[1] * L[1] + L[2] * L[2] - 1); }
double ellipsoid_gap(const Vec3& I, const Vec3& L, double E) {
    return std::abs(L[0] * L[0] / I[0] + L[1] * L[1] / I[1] + L[2] * L[2] / I[2] - 2 * E) / (2 * E);
}

const std::vector<Vec3> bodies{{8, 5, 3}, {3, 2, 1.5}, {1.0001, 1, 0.2}, {5, 4.999, 1}};

}  // namespace

TEST_CASE("every polhode point lies on the sphere and on its ellipsoid, each curve closes",
          "[polhode]") {
    for (const Vec3& I : bodies) {
        const PolhodeRange r = polhode_range(I);
        for (double f : {1e-9, 1e-6, 1e-3, 0.1, 0.3, 0.5, 0.7, 0.9, 0.999, 1 - 1e-6}) {
            const double delta = r.lo + f * (r.hi - r.lo);
            if (std::abs(delta) < 1e-12) continue;  // the separatrix to rounding
            for (int sign : {1, -1}) {
                INFO("I = " << I[0] << ", " << I[1] << ", " << I[2] << "; delta = " << delta
                            << "; sign " << sign);
                const Polhode p = polhode_at(I, delta, 400, sign);
                const Invariants c = invariants(I, delta);
                REQUIRE(p.L.size() == 401);
                double sphere = 0, ellipsoid = 0;
                for (const Vec3& L : p.L) {
                    sphere = std::max(sphere, sphere_gap(L));
                    ellipsoid = std::max(ellipsoid, ellipsoid_gap(I, L, c.E));
                }
                CHECK(sphere < 1e-12);
                CHECK(ellipsoid < 1e-12);
                CHECK(p.sphere_deviation == sphere);
                CHECK(p.ellipsoid_deviation == ellipsoid);
                const Vec3 &a = p.L.front(), &b = p.L.back();
                CHECK(std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]) < 1e-12);
                // the circled axis: 1 when C1 > C3 (below the separatrix), 3 when C3 > C1
                CHECK(p.dc_axis == (c.C1 > c.C3 ? 1 : 3));
                CHECK(p.dc_sign == sign);
                // L never crosses the plane normal to the circled axis
                for (const Vec3& L : p.L) CHECK(L[std::size_t(p.dc_axis - 1)] * sign > 0);
                // eq:C1C3 by hand cancels at the ends of the range: compared to the larger
                CHECK(std::abs(p.C1 - c.C1) < 1e-12 * (c.C1 + c.C3));
                CHECK(std::abs(p.C3 - c.C3) < 1e-12 * (c.C1 + c.C3));
            }
        }
    }
}

TEST_CASE("a polhode is one period of the Jacobi closed form of Euler's equations", "[polhode]") {
    using boost::math::ellint_1;
    using boost::math::jacobi_elliptic;
    for (const Vec3& I : {Vec3{8, 5, 3}, Vec3{3, 2, 1.5}}) {
        const PolhodeRange r = polhode_range(I);
        for (double delta : {r.lo / 2, r.lo * 0.01, r.hi * 0.01, r.hi / 2}) {
            INFO("I1 = " << I[0] << "; delta = " << delta);
            const Invariants c = invariants(I, delta);
            const Polhode p = polhode_at(I, delta, 256);
            const Vec3 s = scaled_rate_factors(I);
            const bool one = c.C1 > c.C3;
            const double Cmax = one ? c.C1 : c.C3, Cmin = one ? c.C3 : c.C1;
            const double k = std::sqrt(Cmin / Cmax);
            CHECK(p.T == Approx(4 * ellint_1(k) / std::sqrt(Cmax)).epsilon(1e-12));
            double worst = 0;
            for (std::size_t j = 0; j < p.L.size(); ++j) {
                const double u = std::sqrt(Cmax) * p.t[j];
                double cn = 0, dn = 0;
                const double sn = jacobi_elliptic(k, u, &cn, &dn);
                // Boost 1.74's dn is wrong at u = K itself (dn² + k² sn² = 0.996 for
                // k = 0.62, measured): dn from sn, which is right there.
                dn = std::sqrt((1 - k * sn) * (1 + k * sn));
                const Vec3 y =
                    one ? Vec3{std::sqrt(c.C1) * dn, std::sqrt(c.C3) * sn, std::sqrt(c.C3) * cn}
                        : Vec3{std::sqrt(c.C1) * cn, std::sqrt(c.C1) * sn, std::sqrt(c.C3) * dn};
                for (int i = 0; i < 3; ++i)
                    worst = std::max(
                        worst, std::abs(I[std::size_t(i)] * y[std::size_t(i)] / s[std::size_t(i)] -
                                        p.L[j][std::size_t(i)]));
            }
            CHECK(worst < 1e-12);
        }
    }
}

TEST_CASE("polhodes at δ from 1e-300 to order one against mpmath's Jacobi functions", "[polhode]") {
    // polhode_mpmath.csv (make_polhode_table.py): L(j T/N) of polhode_at at the exact
    // double δ, at 60 digits and more. Formed with 1 + δ in doubles, δ = -1e-12 moved by
    // 1.1e-16 (the period by 2e-6 relative), and the plateau of |L2| was off by 5e-10.
    const ReferenceTable tab("polhode/polhode_mpmath.csv");
    WorstError worst_L, worst_T;
    std::size_t r = 0;
    while (r < tab.size()) {
        const Vec3 I{tab.number(r, "I1"), tab.number(r, "I2"), tab.number(r, "I3")};
        const double delta = tab.number(r, "delta");
        const int sign = int(tab.number(r, "sign"));
        const int N = int(tab.number(r, "N"));
        const std::string where = "I1 = " + tab.text(r, "I1") + " delta = " + tab.text(r, "delta") +
                                  " sign " + tab.text(r, "sign");
        const Polhode p = polhode_at(I, delta, N, sign);
        REQUIRE(p.L.size() == std::size_t(N) + 1);
        worst_T.update(std::abs(p.T - tab.number(r, "T")) / tab.number(r, "T"), where);
        for (int j = 0; j <= N; ++j, ++r) {
            REQUIRE(int(tab.number(r, "j")) == j);
            const Vec3 want{tab.number(r, "L1"), tab.number(r, "L2"), tab.number(r, "L3")};
            const Vec3& L = p.L[std::size_t(j)];
            worst_L.update(std::hypot(L[0] - want[0], L[1] - want[1], L[2] - want[2]),
                           where + " j = " + std::to_string(j));
        }
    }
    INFO("L: " << worst_L.describe() << "; T: " << worst_T.describe());
    CHECK(worst_L.value < 1e-13);  // |L| = 1: absolute is relative
    CHECK(worst_T.value < 1e-14);
}

TEST_CASE("the separatrix polhodes are two great circles through ±axis 2", "[polhode]") {
    for (const Vec3& I : bodies) {
        const auto sep = separatrix_polhodes(I, 200);
        const double E = 1 / (2 * I[1]);
        for (const Polhode& p : sep) {
            REQUIRE(p.L.size() == 401);
            CHECK(p.dc_axis == 0);
            CHECK(p.branch == Branch::separatrix);
            // through -axis 2, +axis 2 and back to -axis 2, exactly
            CHECK(p.L.front() == Vec3{0, -1, 0});
            CHECK(p.L[200] == Vec3{0, 1, 0});
            CHECK(p.L.back() == Vec3{0, -1, 0});
            for (const Vec3& L : p.L) {
                CHECK(sphere_gap(L) < 1e-15);
                CHECK(ellipsoid_gap(I, L, E) < 1e-15);
            }
            // a plane through axis 2: L3/L1 constant
            const double ratio = p.L[100][2] / p.L[100][0];
            for (std::size_t j = 1; j < p.L.size(); ++j)
                if (std::abs(p.L[j][0]) > 1e-3) CHECK(p.L[j][2] / p.L[j][0] == Approx(ratio));
        }
        // the two circles are mirror images in the 1-2 plane
        CHECK(sep[0].L[100][2] == -sep[1].L[100][2]);
        CHECK(sep[0].L[100][0] == sep[1].L[100][0]);
    }
}

TEST_CASE("polhodes of bodies given by ω(0), and what is refused", "[polhode]") {
    // Fig. 2's T = 16 body: its polhode circles axis 1 (C1 = 1 > C3 = k²).
    const NormalizedBody b = normalized_body(1, 16);
    const Polhode p = polhode(b.inertia, b.omega0, 300);
    CHECK(p.dc_axis == 1);
    CHECK(p.closure < 1e-12);
    CHECK(p.sphere_deviation < 1e-12);
    CHECK(p.ellipsoid_deviation < 1e-12);
    CHECK(p.delta < 0);
    CHECK_THROWS_AS(polhode_range({5, 5, 3}), DomainError);
    CHECK_THROWS_AS(polhode_at({8, 5, 3}, 0, 10), DomainError);
    CHECK_THROWS_AS(polhode_at({8, 5, 3}, -0.375, 10), DomainError);       // I2/I1 - 1
    CHECK_THROWS_AS(polhode_at({8, 5, 3}, 5.0 / 3 - 1, 10), DomainError);  // I2/I3 - 1
    CHECK_THROWS_AS(polhode({8, 5, 3}, {1, 0, 0}, 10), DomainError);       // steady spins: points
    CHECK_THROWS_AS(polhode({8, 5, 3}, {0, 0, 2}, 10), DomainError);
    CHECK_THROWS_AS(polhode({8, 5, 3}, {1, 0, 2}, 10), DomainError);  // C1 = C3 exactly
}
