// SPDX-License-Identifier: BSD-3-Clause
// tests for src/api/arguments.cpp and equation.cpp: the command layer takes typed values
// named by its caller, and every message starts with that name (docs/design.md §3, "The
// command layer"): the flag for the command line, the keyword for Python.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "api/commands.hpp"
#include "api/equation.hpp"

namespace {

namespace api = quartic::api;
using api::Param;

constexpr double inf = std::numeric_limits<double>::infinity();
const double not_a_number = std::numeric_limits<double>::quiet_NaN();

// The times' arguments named as the Python module names them.
api::TimeArgs keyword_times() {
    api::TimeArgs a;
    a.t = {"t"};
    a.t_end = {"t_end"};
    a.samples = {"samples"};
    a.dt = {"dt"};
    return a;
}

// The equation's arguments named as the Python module names them, none given.
api::EquationArgs keyword_equation() {
    api::EquationArgs e;
    e.sigma = {"sigma"};
    e.gamma = {"gamma"};
    e.epsilon = {"epsilon"};
    e.c4 = {"c4"};
    e.c2 = {"c2"};
    e.energy = {"energy"};
    e.x0 = {"x0"};
    e.v0 = {"v0"};
    return e;
}

api::SolveArgs backbone(double sigma, double gamma, double epsilon) {
    api::SolveArgs a{keyword_equation(), keyword_times()};
    a.equation.with_state = true;
    a.equation.sigma.value = sigma;
    a.equation.gamma.value = gamma;
    a.equation.epsilon.value = epsilon;
    return a;
}

// The message read_times or read_equation throws, "" when it reads its arguments.
template <class Args>
std::string refusal(const Args& a) {
    try {
        if constexpr (std::is_same_v<Args, api::TimeArgs>)
            (void)api::read_times(a);
        else
            (void)api::read_equation(a);
    } catch (const api::UsageError& e) {
        return e.what();
    }
    return "";
}

api::TimeArgs times(std::vector<double> t) {
    api::TimeArgs a = keyword_times();
    a.t.value = std::move(t);
    return a;
}

}  // namespace

TEST_CASE("a value is shown as its text when it has one, else as the value", "[api]") {
    const Param<double> dt{"dt", 0.001}, typed{"--dt", 0.001, "1e-3"};
    const Param<double> epsilon{"epsilon", not_a_number};
    const Param<std::vector<double>> inertia{"inertia", std::vector<double>{1, -2, 3.5}};
    const Param<std::vector<std::string>> formats{"formats", std::vector<std::string>{"png", ""}};
    CHECK(api::shown(dt) == "0.001");
    CHECK(api::shown(typed) == "'1e-3'");
    CHECK(api::shown(epsilon) == "nan");
    CHECK(api::shown(inertia) == "[1, -2, 3.5]");
    CHECK(api::shown(formats) == "['png', '']");
}

TEST_CASE("non-finite values are refused naming the keyword", "[api]") {
    api::EquationArgs e = keyword_equation();
    e.sigma.value = 1;
    e.gamma.value = 0;
    for (const double bad : {not_a_number, inf, -inf}) {
        e.epsilon.value = bad;
        CHECK(refusal(e) == "epsilon: expected a finite number, got " + api::shown(e.epsilon));
    }
    CHECK(refusal(e) == "epsilon: expected a finite number, got -inf");
    e.epsilon.value = 0.5;
    e.sigma.value = not_a_number;
    CHECK(refusal(e) == "sigma: expected -1, 0 or 1, got nan");
    e.sigma.value = 0.5;
    CHECK(refusal(e) == "sigma: expected -1, 0 or 1, got 0.5");
}

TEST_CASE("the combination rules speak in the caller's names", "[api]") {
    api::EquationArgs e = keyword_equation();
    CHECK(refusal(e) ==
          "missing the equation: give sigma=S gamma=G epsilon=E or c4=A c2=B energy=E");
    e.sigma.value = 1;
    e.gamma.value = 1;
    e.epsilon.value = 1;
    e.c4.value = 1;
    CHECK(refusal(e) ==
          "c4: the physical form (c4, c2, energy) cannot be combined with the backbone form "
          "(sigma, gamma, epsilon)");

    e = keyword_equation();
    e.sigma = {"--sigma", 1.0, "1"};
    e.gamma = {"--gamma", 0.0, "0"};
    e.epsilon.name = "--epsilon";
    CHECK(refusal(e) == "--epsilon: required to give the energy");
}

TEST_CASE("times given as numbers: refused unless there is one and each is finite", "[api]") {
    CHECK(refusal(times({})) == "t: expected at least one number, got none");
    CHECK(refusal(times({0, not_a_number})) == "t: expected finite numbers, got nan (item 2)");
    CHECK(refusal(times({1, 2, -inf})) == "t: expected finite numbers, got -inf (item 3)");
    const std::vector<double> t{0, 0.1, -2.5, 1e-300, 33};
    CHECK(*api::read_times(times(t)) == t);

    api::TimeArgs with_end = times({1});
    with_end.t_end.value = 2;
    CHECK(refusal(with_end).starts_with("t: cannot be combined with t_end"));
}

TEST_CASE("samples and the step: ranges checked on the numbers", "[api]") {
    api::TimeArgs a = keyword_times();
    a.t_end.value = 2;
    a.samples.value = 1;
    CHECK(refusal(a) == "samples: expected an integer from 2 to 1000000, got 1");
    a.samples = {"--samples", 1'000'001, "1000001"};
    CHECK(refusal(a) == "--samples: expected an integer from 2 to 1000000, got '1000001'");
    a.samples = {"samples", 3};
    a.t_end.value = 0;
    CHECK(refusal(a) == "t_end: expected a nonzero finite time, got 0");
    a.dt.value = -1e-3;
    CHECK_THROWS_WITH(api::read_dt(a), "dt: expected a positive finite step, got -0.001");
    a.dt.value = not_a_number;
    CHECK_THROWS_WITH(api::read_dt(a), "dt: expected a finite number, got nan");
}

TEST_CASE("solve: too many RK4 steps blame t, and no times ask for them", "[api]") {
    api::SolveArgs a = backbone(1, 1, 0.5);
    a.times.t.value = {1e300};
    CHECK_THROWS_WITH(api::solve(a), Catch::StartsWith("t: reaching |t| = 1e+300"));
    a.times.t.value.reset();
    CHECK_THROWS_WITH(api::solve(a), "t: required: give t=[T1, T2, ...] or t_end=T samples=N");
}

TEST_CASE("solve: the same doubles give the same bits, named either way", "[api]") {
    api::SolveArgs a = backbone(1, -1, -0.25);
    a.times.t.value = {0, 0.5, 7.25, -3};
    const auto keyword = api::solve(a);
    a.equation.sigma = {"--sigma", 1.0, "1"};
    a.equation.epsilon = {"--epsilon", -0.25, "-.25"};
    a.times.t = {"--t", std::vector<double>{0, 0.5, 7.25, -3}, "0,0.5,7.25,-3"};
    const auto flag = api::solve(a);
    const auto same_bits = [](const std::vector<double>& x, const std::vector<double>& y) {
        return x.size() == y.size() && std::memcmp(x.data(), y.data(), 8 * x.size()) == 0;
    };
    CHECK(same_bits(keyword.q_spectral, flag.q_spectral));
    CHECK(same_bits(keyword.q_rk4, flag.q_rk4));
}

TEST_CASE("spacecraft: moments and rates as numbers, refused naming the keyword", "[api]") {
    api::SpacecraftArgs a{{"inertia", std::vector<double>{1, 2}},
                          {"omega", std::vector<double>{1, 1, 1}},
                          keyword_times()};
    CHECK_THROWS_WITH(api::spacecraft(a),
                      "inertia: expected three positive moments I1,I2,I3, got 2 numbers in [1, 2]");
    a.inertia.value = {3, 8, 5};
    a.omega.value = {1, not_a_number, 0};
    CHECK_THROWS_WITH(api::spacecraft(a), "omega: expected finite numbers, got nan (item 2)");
    a.omega.value = {1, 0.1, 0.2};
    a.times.dt.value = 0.01;
    CHECK_THROWS_WITH(api::spacecraft(a), "dt: needs sample times (t, or t_end and samples)");
}
