// SPDX-License-Identifier: BSD-3-Clause
// quartic-report spacecraft: E, L², C1, C3 from their definitions (eq:C1C3), the clock
// of eq:Dzhanibekov_period with Boost's K, parity per axis and branch
// (eq:proof_space_class: the axis whose k > 1 is even, with a DC term), moments in any
// order, the symmetric top in closed form, and the CSV of ω(t) against conservation of
// E and L² and the RK4 columns.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <string>
#include <vector>

#include <boost/math/special_functions/ellint_1.hpp>

#include "output_reader.hpp"
#include "run_binary.hpp"

namespace {

using namespace quartic::cli::test;
using Args = std::vector<std::string>;
using V3 = std::array<double, 3>;
using std::numbers::pi;

// A body as given on the command line and as numbers for the references.
struct Body {
    std::string inertia_text, omega_text;
    V3 I, w;
};

bool near(double got, double want, double rel) {
    return std::abs(got - want) <= rel * std::abs(want);
}

double kinetic_energy(const V3& I, const V3& w) {
    return 0.5 * (I[0] * w[0] * w[0] + I[1] * w[1] * w[1] + I[2] * w[2] * w[2]);
}

double momentum_squared(const V3& I, const V3& w) {
    return I[0] * I[0] * w[0] * w[0] + I[1] * I[1] * w[1] * w[1] + I[2] * I[2] * w[2] * w[2];
}

// The reference of eq:C1C3 for one body, its user axes sorted by moment.
struct Reference {
    std::array<int, 3> by_moment;  // user axis indices of the major, intermediate, minor
    double E, L2, C1, C3, T;
    V3 scale;  // |y/ω| of eq:asym_euler, per principal axis
};

Reference reference(const Body& b) {
    Reference r{};
    std::iota(r.by_moment.begin(), r.by_moment.end(), 0);
    std::sort(r.by_moment.begin(), r.by_moment.end(),
              [&](int i, int j) { return b.I[i] > b.I[j]; });
    const double I1 = b.I[r.by_moment[0]], I2 = b.I[r.by_moment[1]], I3 = b.I[r.by_moment[2]];
    const double w1 = b.w[r.by_moment[0]], w2 = b.w[r.by_moment[1]], w3 = b.w[r.by_moment[2]];
    r.E = kinetic_energy(b.I, b.w);
    r.L2 = momentum_squared(b.I, b.w);
    // eq:C1C3 with L² - 2E I3 and 2E I1 - L² written as sums of positive terms.
    const double l2_minus = I1 * (I1 - I3) * w1 * w1 + I2 * (I2 - I3) * w2 * w2;
    const double minus_l2 = I2 * (I1 - I2) * w2 * w2 + I3 * (I1 - I3) * w3 * w3;
    r.C1 = (I1 - I2) / (I1 * I2 * I3) * l2_minus;
    r.C3 = (I2 - I3) / (I1 * I2 * I3) * minus_l2;
    const double cmin = std::min(r.C1, r.C3), cmax = std::max(r.C1, r.C3);
    // eq:Dzhanibekov_period; infinite on the separatrix (Boost's K(1) throws).
    r.T = cmin < cmax ? 4 * boost::math::ellint_1(std::sqrt(cmin / cmax)) / std::sqrt(cmax)
                      : std::numeric_limits<double>::infinity();
    r.scale = {std::sqrt((I1 - I3) * (I1 - I2) / (I2 * I3)),
               std::sqrt((I2 - I3) * (I1 - I2) / (I1 * I3)),
               std::sqrt((I2 - I3) * (I1 - I3) / (I1 * I2))};
    return r;
}

Args body_args(const Body& b, Args extra = {}) {
    Args args = {"spacecraft", "--inertia", b.inertia_text, "--omega", b.omega_text};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
}

YAML::Node body_json(const Body& b) {
    const auto r = run(body_args(b));
    INFO("stderr: " << r.err);
    REQUIRE(r.status == 0);
    REQUIRE(r.err.empty());
    return parse_json(r.out);
}

// Checks one JSON body against the reference: clock, branch, and per axis the class,
// parity, DC term and harmonic orders. `even_axis` is the principal axis (0 major,
// 2 minor) whose k > 1 for this branch.
void check_body(const Body& b, const std::string& branch, int even_principal) {
    const Reference ref = reference(b);
    const auto j = body_json(b);
    CHECK(near(number(j["E"]), ref.E, 1e-15));
    CHECK(near(number(j["L2"]), ref.L2, 1e-15));
    CHECK(near(number(j["C1"]), ref.C1, 1e-14));
    CHECK(near(number(j["C3"]), ref.C3, 1e-14));
    CHECK(near(number(j["T"]), ref.T, 1e-14));
    CHECK(near(number(j["Omega0"]), 2 * pi / ref.T, 1e-14));
    CHECK(string(j["branch"]) == branch);
    const double Omega0 = 2 * pi / ref.T;

    REQUIRE(j["axes"].size() == 3);
    for (int principal = 0; principal < 3; ++principal) {
        const int user = ref.by_moment[principal];
        const auto axis = j["axes"][user];
        INFO("principal axis " << principal + 1 << ", user axis " << user + 1);
        CHECK(integer(axis["axis"]) == user + 1);
        CHECK(integer(axis["class"]) == (principal == 1 ? 2 : 1));
        const bool even = principal == even_principal;
        CHECK(string(axis["parity"]) == (even ? "even" : "odd"));
        CHECK(string(axis["regime"]) == (even ? "even_dc" : "odd"));
        // c4 = ±1/2 gives ζ = 1, so DC = Ω0/ζ in y units is Ω0/scale in units of ω.
        if (even)
            CHECK(near(std::abs(number(axis["dc"])), Omega0 / ref.scale[principal], 1e-14));
        else
            CHECK(number(axis["dc"]) == 0);
        REQUIRE(axis["harmonics"].size() > 0);
        for (const auto& h : axis["harmonics"]) {
            CHECK(integer(h["n"]) % 2 == (even ? 0 : 1));
            CHECK(string(h["kind"]) == (principal == 1 ? "sin" : "cos"));
        }
    }
}

}  // namespace

TEST_CASE("spacecraft: spin near the major axis is C1 > C3, major axis even", "[cli][spacecraft]") {
    check_body({"3,2,1", "1,0.1,0.1", {3, 2, 1}, {1, 0.1, 0.1}}, "C1>C3", 0);
}

TEST_CASE("spacecraft: spin near the minor axis is C3 > C1, minor axis even", "[cli][spacecraft]") {
    check_body({"3,2,1", "0.1,0.1,1", {3, 2, 1}, {0.1, 0.1, 1}}, "C3>C1", 2);
}

TEST_CASE("spacecraft: moments in any order keep the user's axis order", "[cli][spacecraft]") {
    // User axis 2 is the major one, spinning fastest: C1 > C3 with axes[1] even.
    check_body({"1,3,2", "0.2,1,-0.3", {1, 3, 2}, {0.2, 1, -0.3}}, "C1>C3", 0);
    // User axis 1 is the minor one (moments a body can have: each at most the sum of the
    // other two).
    check_body({"1,2,1.5", "1.5,0.1,-0.2", {1, 2, 1.5}, {1.5, 0.1, -0.2}}, "C3>C1", 2);
}

TEST_CASE("spacecraft: on the Dzhanibekov separatrix E = L²/(2 I2)", "[cli][spacecraft]") {
    // I = (6,4,3), ω = (1, 1/2, 2): L² - 2E I3 = 19 and 2E I1 - L² = 38 exactly, so
    // C1 = (I1 - I2) 19 / (I1 I2 I3) = C3 = (I2 - I3) 38 / (I1 I2 I3).
    const Body b{"6,4,3", "1,0.5,2", {6, 4, 3}, {1, 0.5, 2}};
    const Reference ref = reference(b);
    REQUIRE(ref.C1 == ref.C3);
    CHECK(ref.E == Approx(ref.L2 / (2 * 4)).epsilon(1e-15));
    const auto j = body_json(b);
    CHECK(string(j["branch"]) == "separatrix");
    CHECK(is_null(j["T"]));
    CHECK(number(j["Omega0"]) == 0);
    // Every axis is at its separatrix (y1: (+1,-1) at E = C1(C3 - C1)/2 = 0; y3 the
    // same; y2: (-1,+1) at its barrier top): a continuum, no discrete harmonics.
    for (const auto& axis : j["axes"]) {
        INFO("axis " << integer(axis["axis"]));
        CHECK(string(axis["regime"]) == "separatrix");
        CHECK(axis["harmonics"].size() == 0);
    }
}

TEST_CASE("spacecraft: the symmetric top rotates (ω1, ω2) at a constant rate",
          "[cli][spacecraft]") {
    // I1 = I2 = 2, I3 = 1: ω1' = ω2 ω3 (I2 - I3)/I1 = ω2/2, ω2' = -ω1/2, ω3 = 1, so
    // ω1 = 0.3 cos(t/2) + 0.4 sin(t/2), ω2 = 0.4 cos(t/2) - 0.3 sin(t/2); period 4π.
    const Body b{"2,2,1", "0.3,0.4,1", {2, 2, 1}, {0.3, 0.4, 1}};
    const auto j = body_json(b);
    CHECK(near(number(j["Omega0"]), 0.5, 1e-15));
    CHECK(near(number(j["T"]), 4 * pi, 1e-15));
    const auto r = run(body_args(b, {"--t-end", "20", "--samples", "41"}));
    REQUIRE(r.status == 0);
    const Csv csv = parse_csv(r.out);
    REQUIRE(csv.rows.size() == 41);
    for (const auto& row : csv.rows) {
        const double t = row[0];
        CHECK(std::abs(row[1] - (0.3 * std::cos(t / 2) + 0.4 * std::sin(t / 2))) < 1e-14);
        CHECK(std::abs(row[2] - (0.4 * std::cos(t / 2) - 0.3 * std::sin(t / 2))) < 1e-14);
        CHECK(std::abs(row[3] - 1) < 1e-15);
    }
}

TEST_CASE("spacecraft with times: CSV of ω(t), spectral and RK4", "[cli][spacecraft]") {
    const Body b{"1,3,2", "0.2,1,-0.3", {1, 3, 2}, {0.2, 1, -0.3}};
    const auto r = run(body_args(b, {"--t-end", "20", "--samples", "101"}));
    INFO("stderr: " << r.err);
    REQUIRE(r.status == 0);
    CHECK(lines(r.err).size() == 1);
    CHECK(r.err.starts_with("rk4: dt="));
    const Csv csv = parse_csv(r.out);
    CHECK(csv.header == "t,w1_spectral,w2_spectral,w3_spectral,w1_rk4,w2_rk4,w3_rk4");
    REQUIRE(csv.rows.size() == 101);
    CHECK(csv.rows.back()[0] == 20);

    const double E = kinetic_energy(b.I, b.w), L2 = momentum_squared(b.I, b.w);
    for (int i = 0; i < 3; ++i) {
        CHECK(csv.rows[0][4 + i] == b.w[i]);  // RK4 starts from ω(0) itself
        CHECK(std::abs(csv.rows[0][1 + i] - b.w[i]) < 1e-14);
    }
    double gap = 0;
    for (const auto& row : csv.rows) {
        const V3 spectral = {row[1], row[2], row[3]};
        CHECK(near(kinetic_energy(b.I, spectral), E, 1e-13));
        CHECK(near(momentum_squared(b.I, spectral), L2, 1e-13));
        for (int i = 0; i < 3; ++i) gap = std::max(gap, std::abs(row[1 + i] - row[4 + i]));
    }
    CHECK(gap < 1e-9);
}
