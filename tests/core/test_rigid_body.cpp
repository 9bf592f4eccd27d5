// SPDX-License-Identifier: BSD-3-Clause
// The torque-free rigid body (core/rigid_body.hpp) against Euler's equations, eq:C1C3,
// Boost's elliptic integrals and the mpmath tables in tests/data/rigid_body
// (make_euler_table.py: mpmath.odefun at 30 digits, cross-checked against the
// Jacobi-function solution).
#include <catch2/catch.hpp>

#include <boost/math/special_functions/ellint_1.hpp>
#include <boost/math/special_functions/ellint_2.hpp>
#include <boost/math/tools/roots.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "accuracy.hpp"
#include "core/rigid_body.hpp"
#include "reference_table.hpp"

using quartic::core::Branch;
using quartic::core::DomainError;
using quartic::core::Kind;
using quartic::core::Regime;
using quartic::core::TorqueFreeBody;
using quartic::core::Vec3;
using quartic::test::WorstError;

namespace {

// Euler's equations I ω' = (Iω) × ω, written out as a cross product.
Vec3 euler_rhs(const Vec3& I, const Vec3& w) {
    const Vec3 L{I[0] * w[0], I[1] * w[1], I[2] * w[2]};
    const Vec3 cross{L[1] * w[2] - L[2] * w[1], L[2] * w[0] - L[0] * w[2],
                     L[0] * w[1] - L[1] * w[0]};
    return {cross[0] / I[0], cross[1] / I[1], cross[2] / I[2]};
}

double norm(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

struct BodyCase {
    std::string name;
    Vec3 I{}, w0{};
    double T = 0;  // mpmath's period of the state as given (inf at a separatrix)
    std::vector<double> t;
    std::vector<Vec3> w;
};

std::vector<BodyCase> body_cases() {
    const quartic::test::ReferenceTable tab("rigid_body/euler_mpmath.csv");
    std::vector<BodyCase> out;
    for (const std::string& name : tab.distinct("case")) {
        const auto rows = tab.rows_where("case", name);
        BodyCase c;
        c.name = name;
        const std::size_t r0 = rows[0];
        c.I = {tab.number(r0, "I1"), tab.number(r0, "I2"), tab.number(r0, "I3")};
        c.w0 = {tab.number(r0, "w1_0"), tab.number(r0, "w2_0"), tab.number(r0, "w3_0")};
        c.T = tab.text(r0, "T") == "+inf" ? std::numeric_limits<double>::infinity()
                                          : tab.number(r0, "T");
        for (std::size_t r : rows) {
            c.t.push_back(tab.number(r, "t"));
            c.w.push_back({tab.number(r, "w1"), tab.number(r, "w2"), tab.number(r, "w3")});
        }
        out.push_back(std::move(c));
    }
    return out;
}

const BodyCase& find_case(const std::vector<BodyCase>& cases, const std::string& name) {
    for (const auto& c : cases)
        if (c.name == name) return c;
    throw std::runtime_error("no table case " + name);
}

// The user axis holding principal axis p (1 major, 2 intermediate, 3 minor).
const quartic::core::BodyAxis& principal(const TorqueFreeBody& b, int p) {
    for (const auto& a : b.axes())
        if (a.principal == p) return a;
    throw std::runtime_error("no principal axis");
}

}  // namespace

TEST_CASE("The scaled rates obey eq:asym_euler in a right-handed principal frame", "[rigid_body]") {
    // Moments already sorted (a right-handed principal frame): the paper's signs hold.
    for (const Vec3 I : {Vec3{3, 2, 1}, Vec3{8, 5, 3}, Vec3{1.3, 1.001, 1.0}}) {
        const Vec3 w{0.7, -0.45, 1.1};
        const TorqueFreeBody b(I, w);
        Vec3 y{}, dy{}, margin{};
        const Vec3 dw = euler_rhs(I, w);
        const double Lw = norm({I[0] * w[0], I[1] * w[1], I[2] * w[2]}) * norm(w);
        for (int i = 0; i < 3; ++i) {
            REQUIRE(b.axes()[i].principal == i + 1);
            y[i] = b.axes()[i].scale * w[i];
            dy[i] = b.axes()[i].scale * dw[i];
            // the rounding of the cross product (Iω) × ω, carried through the scaling
            margin[i] = 4e-16 * Lw / I[i] * std::abs(b.axes()[i].scale);
        }
        INFO("I = (" << I[0] << ", " << I[1] << ", " << I[2] << ")");
        CHECK(b.axes()[1].scale < 0);  // y2 = -sqrt(...) ω2
        CHECK(dy[0] == Approx(-y[1] * y[2]).margin(margin[0]));
        CHECK(dy[1] == Approx(+y[2] * y[0]).margin(margin[1]));
        CHECK(dy[2] == Approx(-y[0] * y[1]).margin(margin[2]));
    }
    SECTION("moments given in an odd order reflect the frame: the signs flip") {
        // (I2, I1, I3) is a transposition of the sorted order: with y = scale ω taken
        // in sorted order, dy/dt = +(y2 y3, -y3 y1, y1 y2). Hence the body negates ω in
        // such frames (ω is a pseudovector).
        const Vec3 I{2, 3, 1}, w{0.7, -0.45, 1.1};
        const TorqueFreeBody b(I, w);
        const Vec3 dw = euler_rhs(I, w);
        const int user_of[3] = {1, 0, 2};  // principal p is user axis user_of[p]
        Vec3 y{}, dy{};
        for (int p = 0; p < 3; ++p) {
            const auto& a = b.axes()[user_of[p]];
            REQUIRE(a.principal == p + 1);
            y[p] = a.scale * w[user_of[p]];
            dy[p] = a.scale * dw[user_of[p]];
        }
        CHECK(dy[0] == Approx(+y[1] * y[2]).epsilon(1e-14));
        CHECK(dy[1] == Approx(-y[2] * y[0]).epsilon(1e-14));
        CHECK(dy[2] == Approx(+y[0] * y[1]).epsilon(1e-14));
    }
}

TEST_CASE("C1 and C3 from the scaled rates agree with eq:C1C3 in E and L2", "[rigid_body]") {
    for (const BodyCase& c : body_cases()) {
        const TorqueFreeBody b(c.I, c.w0);
        // eq:C1C3 in long double, with the moments sorted by the test.
        long double E = 0, L2 = 0;
        for (int i = 0; i < 3; ++i) {
            E += 0.5L * c.I[i] * c.w0[i] * c.w0[i];
            L2 += (long double)c.I[i] * c.I[i] * c.w0[i] * c.w0[i];
        }
        Vec3 s = c.I;
        std::sort(s.begin(), s.end(), std::greater<>());
        const long double J = (long double)s[0] * s[1] * s[2];
        const long double C1 = (s[0] - (long double)s[1]) / J * (L2 - 2 * E * s[2]);
        const long double C3 = (s[1] - (long double)s[2]) / J * (2 * E * s[0] - L2);
        INFO(c.name);
        CHECK(b.E() == Approx(double(E)).epsilon(1e-15));
        CHECK(b.L2() == Approx(double(L2)).epsilon(1e-15));
        const double scale = std::max(b.C1(), b.C3());
        CHECK(b.C1() == Approx(double(C1)).margin(1e-14 * scale));
        CHECK(b.C3() == Approx(double(C3)).margin(1e-14 * scale));
    }
}

TEST_CASE("omega(t) matches mpmath's integration of Euler's equations", "[rigid_body]") {
    double worst = 0;
    for (const BodyCase& c : body_cases()) {
        const TorqueFreeBody b(c.I, c.w0);
        double scale = 0, err = 0;
        for (std::size_t j = 0; j < c.t.size(); ++j) {
            const Vec3 w = b.omega(c.t[j]);
            scale = std::max(scale, norm(c.w[j]));
            for (int i = 0; i < 3; ++i) err = std::max(err, std::abs(w[i] - c.w[j][i]));
        }
        INFO(c.name << ": branch " << to_string(b.branch())
                    << ", max error / |omega| = " << err / scale);
        CHECK(err <= 1e-12 * scale);
        worst = std::max(worst, err / scale);
        if (std::isfinite(c.T))
            CHECK(b.T() == Approx(c.T).epsilon(1e-12));
        else
            CHECK(b.T() == std::numeric_limits<double>::infinity());
    }
    WARN("worst spectral omega(t) error against mpmath: " << worst << " of |omega|");
}

TEST_CASE("omega(t) holds 1e-13 of |omega| at any distance to the separatrix", "[rigid_body]") {
    // separatrix_mpmath.csv (make_separatrix_table.py): the Jacobi-function motion at 60
    // digits and more, for 1 - Cmin/Cmax from order one down to 1e-299, most bodies
    // started on the plateau, where the intermediate rate is nearly constant and the
    // other two small. Its first case is the spacecraft command's example, whose
    // intermediate rate at T/2 was off by 2.3e-10 when formed as -y_o'/y_e there.
    const quartic::test::ReferenceTable tab("rigid_body/separatrix_mpmath.csv");
    WorstError worst;
    for (const std::string& name : tab.distinct("case")) {
        const auto rows = tab.rows_where("case", name);
        const std::size_t r0 = rows[0];
        const TorqueFreeBody b(tab.triple(r0, "I1", "I2", "I3"),
                               tab.triple(r0, "w1_0", "w2_0", "w3_0"));
        INFO(name);
        CHECK(b.T() == Approx(tab.number(r0, "T")).epsilon(1e-14));
        for (std::size_t r : rows) {
            const Vec3 want = tab.triple(r, "w1", "w2", "w3");
            const Vec3 w = b.omega(tab.number(r, "t"));
            double err = 0;
            for (int i = 0; i < 3; ++i) err = std::max(err, std::abs(w[i] - want[i]));
            worst.update(err / norm(want), name + " t=" + tab.text(r, "t"));
        }
    }
    INFO("omega(t): " << worst.describe() << " of |omega(t)|");
    CHECK(worst.value < 1e-13);
}

TEST_CASE("The paper's spacecraft set-up y(0) = (1, 0, k) gives T = 8, 16, 32", "[rigid_body]") {
    // I = (8, 5, 3) has the exact scalings y = (ω1, -ω2/2, ω3/2): ω(0) = (1, 0, 2k).
    const quartic::test::ReferenceTable sc("rigid_body/spacecraft.csv");
    for (std::size_t r = 0; r < sc.size(); ++r) {
        const double T = sc.number(r, "T");
        // 4 K(k) = T by TOMS 748 in long double (Boost's K forms 1 - k² itself).
        const auto f = [T](long double k) { return 4 * boost::math::ellint_1(k) - T; };
        boost::math::tools::eps_tolerance<long double> tol(60);
        std::uintmax_t iterations = 200;
        const auto [lo, hi] =
            boost::math::tools::toms748_solve(f, 0.5L, 1 - 1e-15L, tol, iterations);
        const double k = double((lo + hi) / 2);
        INFO("T = " << T << ", k = " << k);
        CHECK(k == Approx(sc.number(r, "k")).epsilon(4e-16));

        const TorqueFreeBody b({8, 5, 3}, {1, 0, 2 * k});
        CHECK(b.C1() == 1);
        CHECK(b.C3() == k * k);
        CHECK(b.branch() == Branch::c1_greater);
        // The double k fixes T only to |dT/dk| ulp(k): dK/dk = (E - k'²K)/(k k'²)
        // (DLMF 19.4.1), 8e-12 relative at T = 32.
        const long double kl = k, kp2 = 1 - kl * kl;
        const long double dK =
            (boost::math::ellint_2(kl) - kp2 * boost::math::ellint_1(kl)) / (kl * kp2);
        const double conditioning = double(4 * dK / T) * std::numeric_limits<double>::epsilon();
        CHECK(std::abs(b.T() - T) <= T * (1e-12 + conditioning));
        // ... and to 1e-12 of the period of that state itself (40-digit K).
        CHECK(b.T() == Approx(double(4 * boost::math::ellint_1(kl))).epsilon(1e-12));
        for (const auto& a : b.axes()) CHECK(a.params.T == Approx(b.T()).epsilon(1e-12));
    }
}

TEST_CASE("Parity: the even_dc branch moves from axis 1 to axis 3 across C1 = C3", "[rigid_body]") {
    const auto check_axis = [](const quartic::core::BodyAxis& a, int cls, Regime regime, Kind kind,
                               int parity) {
        INFO("principal axis " << a.principal);
        CHECK(a.params.kind.spectral_class == cls);
        CHECK(a.params.kind.regime == regime);
        CHECK(a.odd_parity == (regime != Regime::even_dc));
        REQUIRE(a.harmonics.size() > 3);
        for (const auto& h : a.harmonics) {
            CHECK(h.kind == kind);
            CHECK(h.n % 2 == parity);
        }
        if (regime == Regime::even_dc)
            CHECK(a.dc != 0);
        else
            CHECK(a.dc == 0);
    };
    struct Expected {
        const char* name;
        Branch branch;
        Regime axis1, axis3;  // even_dc on the axis of the larger constant
    };
    const auto cases = body_cases();
    const Regime even = Regime::even_dc, odd = Regime::odd;
    for (const Expected e : {Expected{"generic_ordered", Branch::c1_greater, even, odd},
                             Expected{"intermediate_first", Branch::c1_greater, even, odd},
                             Expected{"near_separatrix_C1_gt", Branch::c1_greater, even, odd},
                             Expected{"spacecraft_T16", Branch::c1_greater, even, odd},
                             Expected{"near_separatrix_C3_gt", Branch::c3_greater, odd, even}}) {
        const BodyCase& c = find_case(cases, e.name);
        const TorqueFreeBody b(c.I, c.w0);
        INFO(e.name);
        CHECK(b.branch() == e.branch);
        CHECK((b.C1() > b.C3()) == (e.branch == Branch::c1_greater));
        check_axis(principal(b, 1), 1, e.axis1, Kind::cos, e.axis1 == Regime::odd);
        check_axis(principal(b, 2), 2, Regime::odd, Kind::sin, 1);
        check_axis(principal(b, 3), 1, e.axis3, Kind::cos, e.axis3 == Regime::odd);
    }
    SECTION("the DC term is the time average of omega over a period") {
        const BodyCase& c = find_case(cases, "generic_ordered");
        const TorqueFreeBody b(c.I, c.w0);
        const int n = 4096;
        Vec3 mean{};
        for (int j = 0; j < n; ++j) {
            const Vec3 w = b.omega(b.T() * j / n);
            for (int i = 0; i < 3; ++i) mean[i] += w[i] / n;
        }
        for (int i = 0; i < 3; ++i) CHECK(mean[i] == Approx(b.axes()[i].dc).margin(1e-12));
    }
}

TEST_CASE("The separatrix C1 = C3 has an infinite period and the sech/tanh motion",
          "[rigid_body]") {
    const auto cases = body_cases();
    for (const std::string name : {"separatrix", "separatrix_reflected"}) {
        const BodyCase& c = find_case(cases, name);
        const TorqueFreeBody b(c.I, c.w0);
        INFO(name);
        CHECK(b.branch() == Branch::separatrix);
        CHECK(b.C1() == b.C3());
        CHECK(b.Omega0() == 0);
        for (const auto& a : b.axes()) {
            CHECK(a.params.kind.regime == Regime::separatrix);
            CHECK(a.harmonics.empty());
        }
        // Far out the body approaches rotation about the intermediate axis.
        const Vec3 w = b.omega(1e3);
        for (double x : w) CHECK(std::isfinite(x));
        const int middle = principal(b, 2).axis - 1;
        for (int i = 0; i < 3; ++i)
            if (i != middle) CHECK(std::abs(w[i]) < 1e-300);
        CHECK(std::abs(w[middle]) ==  // |y2| -> sqrt(C)
              Approx(std::sqrt(b.C1()) / std::abs(principal(b, 2).scale)).epsilon(1e-14));
    }
    SECTION("steady spin about the major or the minor axis") {
        for (const Vec3 w0 : {Vec3{0.81204122158762315, 0, 0}, Vec3{0, 0, -0.90272544129497279}}) {
            const TorqueFreeBody b({8.2858537965560082, 2.9805442763974686, 1.2970110249889786},
                                   w0);
            CHECK(b.branch() == (w0[0] != 0 ? Branch::c1_greater : Branch::c3_greater));
            CHECK(b.omega(3.7) == w0);
            for (const auto& a : b.axes()) {
                CHECK(a.params.kind.regime == Regime::equilibrium);
                CHECK(a.dc == Approx(w0[a.axis - 1]).epsilon(1e-15));
            }
            // the period of the small oscillations about the spin axis: 2π/sqrt(Cmax)
            CHECK(
                b.T() ==
                Approx(2 * std::numbers::pi / std::sqrt(std::max(b.C1(), b.C3()))).epsilon(1e-15));
        }
    }
    SECTION("spins perturbed by 1e-15 to 1e-18 about the minor axis") {
        // The even_dc axis sits at the bottom of its well to within rounding here; RK4 on
        // Euler's equations is the reference.
        const Vec3 I1{1.9035761066304011, 9.1623861111539018, 3.7577959765591173};
        const Vec3 w1{-0.059523931551255016, -8.7943803218477918e-16, 7.333704414761213e-16};
        const Vec3 I2{6.6822965168710979, 8.3734104227463568, 7.1319721151670183};
        const Vec3 w2{-0.95359439348771924, 3.2183604885165366e-18, 0};
        for (const auto& [I, w0] : {std::pair{I1, w1}, std::pair{I2, w2}}) {
            const TorqueFreeBody b(I, w0);
            const std::vector<double> times{1.0, -5.0, 20.0};
            const auto tr = quartic::core::rk4_rigid_body(I, w0, times, 1e-3);
            for (std::size_t j = 0; j < times.size(); ++j) {
                const Vec3 w = b.omega(times[j]);
                for (int i = 0; i < 3; ++i)
                    CHECK(w[i] == Approx(tr.omega[j][i]).margin(1e-13 * norm(w0)));
            }
            for (const auto& a : b.axes()) {
                CHECK(std::isfinite(a.dc));
                for (const auto& h : a.harmonics) CHECK(std::isfinite(h.coefficient));
            }
        }
    }
    SECTION("rest about the intermediate axis") {
        const TorqueFreeBody b({3, 2, 1}, {0, 1.5, 0});
        CHECK(b.branch() == Branch::separatrix);
        for (const auto& a : b.axes()) CHECK(a.params.kind.regime == Regime::equilibrium);
        CHECK(b.omega(7.5) == Vec3{0, 1.5, 0});
        CHECK(b.axes()[1].dc == Approx(1.5).epsilon(1e-15));
    }
}

TEST_CASE("Equal moments: the symmetric top in closed form, a sphere at rest", "[rigid_body]") {
    SECTION("closed form with the precession rate (I - I3) omega3 / I") {
        const Vec3 I{2, 2, 1}, w0{0.3, -0.4, 1.5};
        const TorqueFreeBody b(I, w0);
        const double Omega = (2 - 1) * 1.5 / 2;
        CHECK(b.symmetric_axis() == 2);
        CHECK(b.precession_rate() == Approx(Omega).epsilon(1e-15));
        CHECK(b.T() == Approx(2 * std::numbers::pi / Omega).epsilon(1e-15));
        CHECK(b.branch() == Branch::c3_greater);  // eq:C1C3: C1 = 0, C3 = Ω²
        CHECK(b.C3() == Approx(Omega * Omega).epsilon(1e-14));
        for (double t : {-3.0, 0.0, 0.7, 11.0}) {
            // ω1' = Ω ω2, ω2' = -Ω ω1 (Euler with I1 = I2)
            const Vec3 w = b.omega(t);
            const double c = std::cos(Omega * t), sn = std::sin(Omega * t);
            CHECK(w[0] == Approx(0.3 * c - 0.4 * sn).margin(1e-15));
            CHECK(w[1] == Approx(-0.4 * c - 0.3 * sn).margin(1e-15));
            CHECK(w[2] == 1.5);
        }
        // The pair: one line at the precession rate, amplitude |(ω1, ω2)| = 0.5.
        for (int i : {0, 1}) {
            REQUIRE(b.axes()[i].harmonics.size() == 1);
            CHECK(b.axes()[i].harmonics[0].n == 1);
            CHECK(std::abs(b.axes()[i].harmonics[0].coefficient) == Approx(0.5).epsilon(1e-14));
            CHECK(b.axes()[i].params.Omega0 == Approx(Omega).epsilon(1e-15));
        }
        CHECK(b.axes()[2].dc == 1.5);
        CHECK(b.axes()[2].harmonics.empty());
    }
    SECTION("an oblate top, the odd moment given second") {
        // I0 = I2 = 1.5 < I1 = 4: Euler gives ω2' = Ω ω0, ω0' = -Ω ω2, Ω = (1.5 - 4) ω1/1.5.
        const Vec3 w0{-0.6, 0.9, 0.25};
        const TorqueFreeBody b({1.5, 4, 1.5}, w0);
        const double Omega = (1.5 - 4) * 0.9 / 1.5;
        CHECK(b.symmetric_axis() == 1);
        CHECK(b.precession_rate() == Approx(Omega).epsilon(1e-15));
        CHECK(b.branch() == Branch::c1_greater);  // eq:C1C3: C1 = Ω², C3 = 0
        CHECK(b.C1() == Approx(Omega * Omega).epsilon(1e-14));
        CHECK(b.C3() == 0);
        for (double t : {-3.0, 0.7, 11.0}) {
            const Vec3 w = b.omega(t);
            const double c = std::cos(Omega * t), sn = std::sin(Omega * t);
            CHECK(w[2] == Approx(w0[2] * c + w0[0] * sn).margin(1e-15));
            CHECK(w[0] == Approx(w0[0] * c - w0[2] * sn).margin(1e-15));
            CHECK(w[1] == w0[1]);
        }
    }
    SECTION("a sphere keeps omega constant, with nothing infinite or NaN but T") {
        const TorqueFreeBody b({2, 2, 2}, {0.1, -0.2, 0.3});
        CHECK(b.omega(5.0) == Vec3{0.1, -0.2, 0.3});
        CHECK(b.T() == std::numeric_limits<double>::infinity());
        CHECK(b.Omega0() == 0);
        for (const auto& a : b.axes()) {
            CHECK(a.params.kind.regime == Regime::equilibrium);
            CHECK(std::isfinite(a.dc));
            CHECK(std::isfinite(a.energy));
        }
    }
}

TEST_CASE("Scaling omega by r scales time by 1/r, scaling the moments changes nothing",
          "[rigid_body]") {
    // Far outside the range where squares of rates or products of moments are finite.
    const Vec3 I{3, 2, 1}, w0{1.0, 0.5, -0.7};
    const TorqueFreeBody ref(I, w0);
    for (const double r : {1e-200, 3e150}) {
        const TorqueFreeBody b({I[0] * 1e-300, I[1] * 1e-300, I[2] * 1e-300},
                               {r * w0[0], r * w0[1], r * w0[2]});
        INFO("r = " << r);
        CHECK(b.T() == Approx(ref.T() / r).epsilon(1e-14));
        CHECK(b.branch() == ref.branch());
        if (std::isnormal(r * r))  // C1 itself underflows at r = 1e-200
            CHECK(b.C1() / (r * r) == Approx(ref.C1()).epsilon(1e-14));
        for (double t : {0.3, 4.1}) {
            const Vec3 w = b.omega(t / r), wr = ref.omega(t);
            for (int i = 0; i < 3; ++i) CHECK(w[i] / r == Approx(wr[i]).margin(1e-14));
        }
        for (int i = 0; i < 3; ++i) {
            CHECK(b.axes()[i].dc / r == Approx(ref.axes()[i].dc).margin(1e-14));
            CHECK(b.axes()[i].params.Omega0 / r == Approx(ref.axes()[i].params.Omega0));
        }
        const Vec3 w_r{r * w0[0], r * w0[1], r * w0[2]};
        const double dt = quartic::core::default_rk4_step(I, w_r);
        CHECK(dt == Approx(quartic::core::default_rk4_step(I, w0) / r));
        // RK4 too (at r = 1e-200 the products of rates would underflow to 0)
        const std::vector<double> times{3.0 / r, -7.0 / r};
        const auto tr = quartic::core::rk4_rigid_body(I, w_r, times, dt);
        for (std::size_t j = 0; j < times.size(); ++j)
            for (int i = 0; i < 3; ++i)
                CHECK(tr.omega[j][i] / r == Approx(b.omega(times[j])[i] / r).margin(1e-10));
    }
}

TEST_CASE("Bad moments or a body at rest are refused with a clear message", "[rigid_body]") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    for (const Vec3 I : {Vec3{0, 1, 2}, Vec3{-1, 1, 2}, Vec3{nan, 1, 2}, Vec3{inf, 1, 2}}) {
        CHECK_THROWS_AS(TorqueFreeBody(I, {1, 0, 0}), DomainError);
        CHECK_THROWS_WITH(TorqueFreeBody(I, {1, 0, 0}), Catch::Contains("moments of inertia"));
    }
    CHECK_THROWS_WITH(TorqueFreeBody({3, 2, 1}, {0, 0, 0}),
                      Catch::Contains("nonzero angular velocity"));
    CHECK_THROWS_AS(TorqueFreeBody({3, 2, 1}, {nan, 0, 1}), DomainError);
    const std::vector<double> times{1.0};
    CHECK_THROWS_AS(quartic::core::rk4_rigid_body({3, 2, 1}, {1, 0, 0}, times, 0.0), DomainError);
    CHECK_THROWS_AS(quartic::core::rk4_rigid_body({3, 2, 1}, {0, 0, 0}, times, 1e-3), DomainError);
}

TEST_CASE("RK4 on Euler's equations agrees with the spectral solution", "[rigid_body]") {
    const auto cases = body_cases();
    double worst = 0, worst_drift = 0;
    for (const std::string name :
         {"generic_unordered", "intermediate_first", "close_moments", "near_separatrix_C1_gt",
          "near_separatrix_C3_gt", "near_separatrix_generic_C1_gt", "symmetric_oblate_middle",
          "spacecraft_T8"}) {
        const BodyCase& c = find_case(cases, name);
        const TorqueFreeBody b(c.I, c.w0);
        std::vector<double> times;
        for (int j = -40; j <= 100; ++j) times.push_back(b.T() * j / 10 + 0.01 * j);  // to 10 T
        const double dt = quartic::core::default_rk4_step(c.I, c.w0);
        const auto tr = quartic::core::rk4_rigid_body(c.I, c.w0, times, dt);
        REQUIRE(tr.t == times);
        double err = 0, scale = 0;
        for (std::size_t j = 0; j < times.size(); ++j) {
            const Vec3 w = b.omega(times[j]);
            scale = std::max(scale, norm(w));
            for (int i = 0; i < 3; ++i) err = std::max(err, std::abs(w[i] - tr.omega[j][i]));
        }
        INFO(name << ": dt = " << dt << ", RK4 - spectral = " << err / scale
                  << " of |omega|, energy drift " << tr.energy_drift << ", L2 drift "
                  << tr.momentum_drift);
        CHECK(err <= 1e-9 * scale);
        CHECK(tr.energy_drift <= 1e-10);
        CHECK(tr.momentum_drift <= 1e-10);
        worst = std::max(worst, err / scale);
        worst_drift = std::max({worst_drift, tr.energy_drift, tr.momentum_drift});
    }
    WARN("RK4 (default step, 14 periods) vs spectral: worst " << worst << " of |omega|, drift "
                                                              << worst_drift);
}
