// tests for src/api/equation.cpp and arguments.cpp: times given as numbers (the Python
// module's arrays) are read and refused exactly as the text of --t would be.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "api/commands.hpp"
#include "api/equation.hpp"

namespace {

using quartic::api::TimeArgs;
using quartic::api::UsageError;

// The message read_times throws, "" when it reads the times.
std::string refusal(const TimeArgs& a) {
    try {
        (void)quartic::api::read_times(a);
    } catch (const UsageError& e) {
        return e.what();
    }
    return "";
}

TimeArgs text(std::string t) {
    TimeArgs a;
    a.t.text = std::move(t);
    return a;
}

TimeArgs values(std::vector<double> t) {
    TimeArgs a;
    a.t_values = std::move(t);
    return a;
}

TimeArgs ending(TimeArgs a, std::string t_end) {
    a.t_end.text = std::move(t_end);
    return a;
}

// solve's arguments for an equation in the backbone form.
quartic::api::SolveArgs backbone(std::string sigma, std::string gamma, std::string epsilon) {
    quartic::api::SolveArgs a;
    a.equation.sigma.text = std::move(sigma);
    a.equation.gamma.text = std::move(gamma);
    a.equation.epsilon.text = std::move(epsilon);
    return a;
}

// solve's arguments for a physical equation from the state (x0, v0).
quartic::api::SolveArgs from_state(std::string c4, std::string c2, std::string x0, std::string v0) {
    quartic::api::SolveArgs a;
    a.equation.c4.text = std::move(c4);
    a.equation.c2.text = std::move(c2);
    a.equation.x0.text = std::move(x0);
    a.equation.v0.text = std::move(v0);
    return a;
}

}  // namespace

TEST_CASE("times as numbers: the doubles of their text", "[api]") {
    const std::vector<double> t{0, 0.1, -2.5, 1e-300, 33};
    CHECK(*quartic::api::read_times(values(t)) ==
          *quartic::api::read_times(text("0,0.1,-2.5,1e-300,33")));
}

TEST_CASE("times as numbers: refused with the message of their text", "[api]") {
    constexpr double inf = std::numeric_limits<double>::infinity();
    CHECK(refusal(values({0, std::nan("")})) == refusal(text("0,nan")));
    CHECK(refusal(values({1, -inf})) == refusal(text("1,-inf")));
    CHECK(refusal(values({})) == refusal(text("")));
    CHECK_FALSE(refusal(text("")).empty());

    const TimeArgs with_end = ending(values({1}), "2");
    CHECK(refusal(with_end) == refusal(ending(text("1"), "2")));
    CHECK(refusal(with_end).starts_with("--t: cannot be combined with --t-end"));
}

TEST_CASE("times as numbers: too many RK4 steps blame --t", "[api]") {
    quartic::api::SolveArgs a = backbone("1", "1", "0.5");
    a.times.t_values = {1e300};
    CHECK_THROWS_WITH(quartic::api::solve(a), Catch::StartsWith("--t: reaching |t| = 1e+300"));
}

TEST_CASE("solve: times as numbers give the bits of their text", "[api]") {
    quartic::api::SolveArgs a = from_state("0.3", "-2.1", "1", "0.5");
    a.times.t_values = {0, 0.5, 7.25, -3};
    const auto from_values = quartic::api::solve(a);
    a.times.t_values.reset();
    a.times.t.text = std::string("0,0.5,7.25,-3");
    const auto from_text = quartic::api::solve(a);
    const auto same_bits = [](const std::vector<double>& x, const std::vector<double>& y) {
        return x.size() == y.size() && std::memcmp(x.data(), y.data(), 8 * x.size()) == 0;
    };
    CHECK(same_bits(from_values.q_spectral, from_text.q_spectral));
    CHECK(same_bits(from_values.q_rk4, from_text.q_rk4));
}
