// SPDX-License-Identifier: BSD-3-Clause
// quartic-report solve: CSV shape, closed forms (the harmonic oscillator, the two
// separatrices sqrt2 sech(sqrt2 τ) and tanh τ of eq:spectral_sep) and agreement of the
// series with the RK4 column it prints.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <boost/math/special_functions/jacobi_elliptic.hpp>

#include "output_reader.hpp"
#include "run_binary.hpp"

namespace {

using namespace quartic::cli::test;
using Args = std::vector<std::string>;

Csv solve(const Args& flags) {
    Args args = {"solve"};
    args.insert(args.end(), flags.begin(), flags.end());
    const auto r = run(args);
    INFO("stderr: " << r.err);
    REQUIRE(r.status == 0);
    REQUIRE(lines(r.err).size() == 1);
    CHECK(r.err.starts_with("rk4: dt="));
    const Csv csv = parse_csv(r.out);
    CHECK(csv.header == "t,q_spectral,q_rk4");
    return csv;
}

// max over the rows of |column(row) - f(t)|
template <class F>
double max_error(const Csv& csv, std::size_t column, F f) {
    double worst = 0;
    for (const auto& row : csv.rows) worst = std::max(worst, std::abs(row[column] - f(row[0])));
    return worst;
}

double max_gap(const Csv& csv) {
    double worst = 0;
    for (const auto& row : csv.rows) worst = std::max(worst, std::abs(row[1] - row[2]));
    return worst;
}

double amplitude(const Csv& csv) {
    double a = 0;
    for (const auto& row : csv.rows) a = std::max(a, std::abs(row[2]));
    return a;
}

}  // namespace

TEST_CASE("solve: the harmonic archetype from the canonical state", "[cli][solve]") {
    // (0,+1): q = sqrt(ε) cos(sqrt2 τ) (eq:simple_harmonic_sols); times kept as given.
    const auto csv =
        solve({"--sigma", "0", "--gamma", "1", "--epsilon", "0.7", "--t", "0,0.5,1,2,10,-3"});
    REQUIRE(csv.rows.size() == 6);
    const std::vector<double> t = {0, 0.5, 1, 2, 10, -3};
    for (std::size_t i = 0; i < t.size(); ++i) CHECK(csv.rows[i][0] == t[i]);
    auto q = [](double s) { return std::sqrt(0.7) * std::cos(std::sqrt(2.0) * s); };
    CHECK(max_error(csv, 1, q) < 1e-14);
    CHECK(max_error(csv, 2, q) < 1e-9);
}

TEST_CASE("solve: --t-end T --samples N gives N points from 0 to T", "[cli][solve]") {
    const auto csv = solve(
        {"--sigma", "0", "--gamma", "1", "--epsilon", "1", "--t-end", "10", "--samples", "11"});
    REQUIRE(csv.rows.size() == 11);
    for (std::size_t i = 0; i < 11; ++i) CHECK(csv.rows[i][0] == static_cast<double>(i));
    const auto two = solve(
        {"--sigma", "0", "--gamma", "1", "--epsilon", "1", "--t-end", "-0.3", "--samples", "2"});
    REQUIRE(two.rows.size() == 2);
    CHECK(two.rows[0][0] == 0);
    CHECK(two.rows[1][0] == -0.3);
}

TEST_CASE("solve: the harmonic oscillator from (x0, v0) in physical units", "[cli][solve]") {
    // U = 2x²: x = x0 cos 2t + (v0/2) sin 2t.
    const auto csv = solve({"--c4", "0", "--c2", "2", "--x0", "0.3", "--v0", "-0.4", "--t-end", "5",
                            "--samples", "51"});
    REQUIRE(csv.rows.size() == 51);
    auto x = [](double t) { return 0.3 * std::cos(2 * t) - 0.2 * std::sin(2 * t); };
    CHECK(max_error(csv, 1, x) < 1e-14);
    CHECK(max_error(csv, 2, x) < 1e-9);
}

TEST_CASE("solve: the separatrices are sech and tanh", "[cli][solve]") {
    SECTION("(+1,-1) at ε = 0: q = sqrt2 sech(sqrt2 τ)") {
        const auto csv = solve(
            {"--sigma", "1", "--gamma", "-1", "--epsilon", "0", "--t-end", "4", "--samples", "41"});
        auto q = [](double t) { return std::sqrt(2.0) / std::cosh(std::sqrt(2.0) * t); };
        CHECK(max_error(csv, 1, q) < 1e-14);
        // The RK4 reference is held to the design's 1e-10 target with a margin of 10.
        CHECK(max_error(csv, 2, q) < 1e-9);
    }
    SECTION("(-1,+1) at ε = 1/2: q = tanh τ") {
        const auto csv = solve({"--sigma", "-1", "--gamma", "1", "--epsilon", "0.5", "--t-end", "4",
                                "--samples", "41"});
        auto q = [](double t) { return std::tanh(t); };
        CHECK(max_error(csv, 1, q) < 1e-14);
        CHECK(max_error(csv, 2, q) < 1e-9);
    }
}

TEST_CASE("solve: the canonical initial condition of each class", "[cli][solve]") {
    // Class 1 starts at sqrt A1 = sqrt(sqrt(1 + 2ε) - 1) for (+1,+1); class 2 at 0.
    const auto c1 = solve({"--sigma", "1", "--gamma", "1", "--epsilon", "0.3", "--t", "0"});
    CHECK(std::abs(c1.rows[0][1] - std::sqrt(std::sqrt(1.6) - 1)) < 1e-15);
    CHECK(c1.rows[0][2] == c1.rows[0][2]);  // a number
    const auto c2 = solve({"--sigma", "-1", "--gamma", "1", "--epsilon", "0.3", "--t", "0"});
    CHECK(std::abs(c2.rows[0][1]) < 1e-15);
    CHECK(c2.rows[0][2] == 0);
}

TEST_CASE("solve: the series agrees with RK4 in every bound regime", "[cli][solve]") {
    const std::vector<Args> cases = {
        {"--sigma", "1", "--gamma", "1", "--epsilon", "0.3"},
        {"--sigma", "1", "--gamma", "0", "--epsilon", "0.5"},
        {"--sigma", "1", "--gamma", "-1", "--epsilon", "-0.3"},
        {"--sigma", "1", "--gamma", "-1", "--epsilon", "0.3"},
        {"--sigma", "-1", "--gamma", "1", "--epsilon", "0.3"},
        {"--c4", "2", "--c2", "3", "--energy", "0.9"},
        {"--c4", "0.25", "--c2", "-1", "--energy", "-0.5"},
        {"--sigma", "1", "--gamma", "1", "--x0", "0.5", "--v0", "0.7"},
        {"--sigma", "1", "--gamma", "-1", "--x0", "0.2", "--v0", "-1.1"},
        {"--sigma", "-1", "--gamma", "1", "--x0", "0.3", "--v0", "-0.2"},
        {"--c4", "-0.5", "--c2", "2", "--x0", "-0.7", "--v0", "0.4"},
    };
    for (Args flags : cases) {
        flags.insert(flags.end(), {"--t-end", "20", "--samples", "201"});
        std::string text;
        for (const auto& f : flags) text += f + " ";
        INFO(text);
        const auto csv = solve(flags);
        REQUIRE(csv.rows.size() == 201);
        CHECK(max_gap(csv) < 1e-9 * amplitude(csv));
    }
}

TEST_CASE("solve: a trapped start stays in its well", "[cli][solve]") {
    // (+1,-1) from q = -1.2 at rest: ε = V(-1.2) < 0, the left well.
    const auto csv = solve({"--sigma", "1", "--gamma", "-1", "--x0", "-1.2", "--v0", "0", "--t-end",
                            "15", "--samples", "151"});
    CHECK(csv.rows[0][1] == Approx(-1.2).epsilon(1e-15));
    for (const auto& row : csv.rows) CHECK(row[1] < 0);
    CHECK(max_gap(csv) < 1e-9 * amplitude(csv));
}

TEST_CASE("solve: RK4 diagnostics on one stderr line, or none with --quiet", "[cli][solve]") {
    const Args eq = {"solve", "--sigma", "1", "--gamma", "1", "--epsilon", "0.3", "--t", "1,2"};
    Args with_step = eq;
    with_step.insert(with_step.end(), {"--dt", "1e-3"});
    const auto r = run(with_step);
    REQUIRE(r.status == 0);
    CHECK(lines(r.err).size() == 1);
    CHECK(r.err.starts_with("rk4: dt=0.001 energy drift="));
    Args quiet = eq;
    quiet.push_back("--quiet");
    const auto q = run(quiet);
    CHECK(q.status == 0);
    CHECK(q.err.empty());
    CHECK(lines(q.out).size() == 3);
}

TEST_CASE("solve: a tiny amplitude is the harmonic limit", "[cli][solve]") {
    // (+1,+1) from (x0, 0): the quartic term shifts the frequency by O(x0²), so
    // q = x0 cos(sqrt2 t) to round-off. At these amplitudes k ~ x0/sqrt2 and the
    // exponent κΩ0/Ω_L ~ ln(4/k) reaches 350, which multiplies its own round-off in
    // c_1 = 2Ω0/(ζ cosh(κΩ0/Ω_L)) by as much: hence 1e-13, not a few 1e-16.
    for (const std::string x0 : {"1e-20", "1e-100", "1e-150"}) {
        INFO("x0 = " << x0);
        const double a = std::stod(x0);
        const auto csv =
            solve({"--sigma", "1", "--gamma", "1", "--x0", x0, "--v0", "0", "--t", "0,0.5,1,3"});
        CHECK(max_error(csv, 1, [&](double t) { return a * std::cos(std::sqrt(2.0) * t); }) <
              1e-13 * a);
    }
    // The canonical start at ε: sqrt A1 = sqrt(sqrt(1 + 2ε) - 1) = sqrt(ε) (1 - ε/4 ...).
    const auto csv = solve({"--sigma", "1", "--gamma", "1", "--epsilon", "1e-300", "--t", "0,2"});
    CHECK(max_error(csv, 1, [](double t) { return 1e-150 * std::cos(std::sqrt(2.0) * t); }) <
          1e-13 * 1e-150);
}

namespace {

// The time named by the note "... left the motion's region ... at t = T ..." on stderr.
double time_left(const std::string& err) {
    const auto at = err.find("at t = ");
    REQUIRE(at != std::string::npos);
    return std::stod(err.substr(at + 7));
}

}  // namespace

TEST_CASE("solve: an RK4 reference that leaves the motion's region ends its column",
          "[cli][solve]") {
    // The (-1,+1) separatrix in physical units: E = 1 = c2²/(4|c4|), the barrier top, so
    // x = tanh(sqrt2 t) (eq:spectral_sep: Ω_L = sqrt(c2 + r), r = 0). The RK4 reference
    // drifts over the unstable barrier x = 1 and runs away; the exact column stays and
    // the RK4 one is empty from where it left |x| <= (1 + 1e-6) max|x| (docs/design.md §3).
    for (const Args& step : {Args{}, Args{"--dt", "1e-4"}}) {
        Args args = {"solve", "--c4",    "-1", "--c2",      "2",  "--energy",
                     "1",     "--t-end", "15", "--samples", "151"};
        args.insert(args.end(), step.begin(), step.end());
        const auto r = run(args);
        INFO("stderr: " << r.err);
        REQUIRE(r.status == 0);
        const auto err = lines(r.err);
        REQUIRE(err.size() == 2);
        CHECK(err[0].starts_with("rk4: dt="));
        CHECK(err[1].find("left the motion's region") != std::string::npos);
        const double left = time_left(err[1]);
        CHECK(left > 5);
        CHECK(left < 15);
        const Csv csv = parse_csv(r.out);
        REQUIRE(csv.rows.size() == 151);
        CHECK(max_error(csv, 1, [](double t) { return std::tanh(std::sqrt(2.0) * t); }) < 1e-14);
        for (const auto& row : csv.rows) {
            INFO("t = " << row[0]);
            if (row[0] < left) {
                CHECK(std::abs(row[2]) <= 1 + 1e-6);
                if (row[0] <= 5)
                    CHECK(std::abs(row[2] - std::tanh(std::sqrt(2.0) * row[0])) < 1e-9);
            } else {
                CHECK(std::isnan(row[2]));  // an empty cell
            }
        }
        CHECK(r.out.find(",\n") != std::string::npos);  // the empty cells end their rows
    }
}

TEST_CASE("solve: the pure quartic at rest is x(t) = 0, as every rest at x = 0", "[cli][solve]") {
    // U = c4 x^4 at x = 0, v = 0: U' = U'' = 0 there, no time scale, and the motion is
    // the constant 0 like every other rest state (docs/design.md §3).
    for (const Args& eq : {Args{"--c4", "1", "--c2", "0", "--energy", "0"},
                           Args{"--c4", "1", "--c2", "0", "--x0", "0", "--v0", "0"},
                           Args{"--sigma", "1", "--gamma", "0", "--epsilon", "0"},
                           Args{"--c4", "0", "--c2", "0", "--x0", "0", "--v0", "0"},
                           // the rest at the top of a runaway archetype's hill, U'(0) = 0
                           Args{"--c4", "-1", "--c2", "0", "--x0", "0", "--v0", "0"},
                           Args{"--sigma", "-1", "--gamma", "-1", "--x0", "0", "--v0", "0"}}) {
        Args flags = eq;
        flags.insert(flags.end(), {"--t", "0,1,-2,100"});
        std::string text;
        for (const auto& f : flags) text += f + " ";
        INFO(text);
        const auto csv = solve(flags);
        REQUIRE(csv.rows.size() == 4);
        for (const auto& row : csv.rows) {
            CHECK(row[1] == 0);
            CHECK(row[2] == 0);
        }
    }
}

TEST_CASE("solve: pure quartic motions far below 1e-180, in power-of-two units", "[cli][solve]") {
    // U = c4 x^4 from (x0, 0): v² = 2 c4 (x0^4 - x^4) = -2 c4 (x² - x0²)(x² + x0²), so
    // A1 = x0², A2 = -x0², ζ = sqrt(2 c4), Ω_L = ζ sqrt(A1 - A2) = 2 sqrt(c4) |x0| and
    // k = ζ sqrt(A1)/Ω_L = 1/sqrt2 (eq:spectral_scale, eq:spectral_params): x(t) =
    // x0 cn(2 sqrt(c4) |x0| t, 1/sqrt2) (eq:jacobi_sols; x'' = -4 c4 x³ by DLMF 22.13.1).
    // x0^4 underflows here; the reference is Boost's cn.
    struct Case {
        std::string c4, x0;
    };
    for (const Case& c : {Case{"1", "1e-200"}, Case{"3e5", "-2.5e-190"}, Case{"1e300", "1e-250"},
                          Case{"1", "4e-181"}}) {
        INFO("c4 = " << c.c4 << ", x0 = " << c.x0);
        const double c4 = std::stod(c.c4), x0 = std::stod(c.x0);
        const double rate = 2 * std::sqrt(c4) * std::abs(x0);  // Ω_L
        std::string times;
        for (const double s : {0.0, 0.5, 1.0, 2.0, 3.7, 10.0, 25.0}) {
            char t[32];
            std::snprintf(t, sizeof t, "%.17g", s / rate);
            if (!times.empty()) times += ',';
            times += t;
        }
        const auto csv =
            solve({"--c4", c.c4, "--c2", "0", "--x0", c.x0, "--v0", "0", "--t", times});
        REQUIRE(csv.rows.size() == 7);
        const auto cn = [&](double t) {
            return x0 * boost::math::jacobi_cn(1 / std::sqrt(2.0), rate * t);
        };
        CHECK(max_error(csv, 1, cn) < 1e-13 * std::abs(x0));
        CHECK(max_error(csv, 2, cn) < 1e-9 * std::abs(x0));
        CHECK(csv.rows[2][1] != x0);  // it moves
    }
}
