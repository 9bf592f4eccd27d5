// SPDX-License-Identifier: BSD-3-Clause
// quartic-report pendulum against closed forms the core does not produce: the
// lemniscatic case k² = 1/2 (K = K' = Γ(1/4)²/(4√π), so the lines are 4Ω0 sech(nπ/2) in
// libration and 4Ω0 sech(nπ/2) at even n in rotation), the separatrix 2ω0 sech(ω0 t), the
// RK4 columns beside the exact ones, and its refusals.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "output_reader.hpp"
#include "run_binary.hpp"

namespace {

using namespace quartic::cli::test;
using Args = std::vector<std::string>;

constexpr double pi = std::numbers::pi;
// K(1/√2) = Γ(1/4)²/(4√π) (DLMF 19.20.2)
const double K_lemniscatic = std::pow(std::tgamma(0.25), 2) / (4 * std::sqrt(pi));

Result pendulum(const Args& flags) {
    Args args = {"pendulum"};
    args.insert(args.end(), flags.begin(), flags.end());
    return run(args);
}

YAML::Node params(const Args& flags) {
    const auto r = pendulum(flags);
    INFO("stderr: " << r.err);
    REQUIRE(r.status == 0);
    CHECK(r.err.empty());
    return parse_json(r.out);
}

Csv samples(const Args& flags) {
    const auto r = pendulum(flags);
    INFO("stderr: " << r.err);
    REQUIRE(r.status == 0);
    CHECK(r.err.starts_with("rk4: dt="));
    const Csv csv = parse_csv(r.out);
    CHECK(csv.header == "t,theta,dtheta,theta_rk4,dtheta_rk4");
    return csv;
}

}  // namespace

TEST_CASE("pendulum: every field, in order", "[cli][pendulum]") {
    const auto j = params({"--omega0", "1", "--energy", "1"});
    std::vector<std::string> keys;
    for (const auto& kv : j) keys.push_back(kv.first.as<std::string>());
    CHECK(keys == std::vector<std::string>{"omega0", "energy", "regime", "k", "k2", "kp2", "K",
                                           "K_prime", "T", "period", "Omega0", "decay", "theta_max",
                                           "rate_dc", "shift", "rate_harmonics",
                                           "angle_harmonics"});
}

TEST_CASE("pendulum: libration at k² = 1/2, the lemniscatic lines", "[cli][pendulum]") {
    const double w = 2;
    const auto j = params({"--omega0", "2", "--energy", "4"});  // E/(2ω0²) = 1/2
    CHECK(string(j["regime"]) == "libration");
    CHECK(number(j["T"]) == Approx(4 * K_lemniscatic / w).epsilon(1e-15));
    CHECK(number(j["period"]) == number(j["T"]));
    CHECK(number(j["theta_max"]) == Approx(pi / 2).epsilon(1e-15));  // 2 asin(1/√2)
    const double Omega0 = 2 * pi / number(j["T"]);
    const auto& rate = j["rate_harmonics"];
    REQUIRE(rate.size() > 10);
    for (std::size_t i = 0; i < 5; ++i) {
        const int n = int(2 * i + 1);
        CHECK(integer(rate[i]["n"]) == n);
        CHECK(string(rate[i]["kind"]) == "cos");
        CHECK(number(rate[i]["coefficient"]) ==
              Approx(4 * Omega0 / std::cosh(n * pi / 2)).epsilon(1e-14));
        CHECK(number(j["angle_harmonics"][i]["coefficient"]) ==
              Approx(4 / (n * std::cosh(n * pi / 2))).epsilon(1e-14));
        CHECK(string(j["angle_harmonics"][i]["kind"]) == "sin");
    }
}

TEST_CASE("pendulum: rotation at k² = 1/2, even lines about the mean rate", "[cli][pendulum]") {
    const auto j = params({"--omega0", "1", "--energy", "4"});  // k² = 2ω0²/E = 1/2
    CHECK(string(j["regime"]) == "rotation");
    CHECK(number(j["period"]) == Approx(2 * K_lemniscatic * std::sqrt(0.5)).epsilon(1e-15));
    CHECK(number(j["T"]) == 2 * number(j["period"]));
    const double Omega0 = 2 * pi / number(j["T"]);
    CHECK(number(j["rate_dc"]) == Approx(2 * Omega0).epsilon(1e-15));
    const auto& rate = j["rate_harmonics"];
    REQUIRE(rate.size() > 5);
    for (std::size_t i = 0; i < 4; ++i) {
        const int n = int(2 * i + 2);
        CHECK(integer(rate[i]["n"]) == n);
        CHECK(number(rate[i]["coefficient"]) ==
              Approx(4 * Omega0 / std::cosh(n * pi / 2)).epsilon(1e-14));
    }
    CHECK(j["angle_harmonics"].size() == 0);
}

TEST_CASE("pendulum: the separatrix is 2ω0 sech(ω0 t), RK4 beside it", "[cli][pendulum]") {
    const auto j = params({"--omega0", "1.5", "--energy", "4.5"});
    CHECK(string(j["regime"]) == "separatrix");
    CHECK(j["T"].IsNull());
    CHECK(j["rate_harmonics"].size() == 0);
    const Csv csv = samples({"--omega0", "1.5", "--energy", "4.5", "--t", "-2,0,0.5,3"});
    REQUIRE(csv.rows.size() == 4);
    for (const auto& row : csv.rows) {
        const double x = 1.5 * row[0];
        CHECK(std::abs(row[1] - (4 * std::atan(std::exp(x)) - pi)) <= 1e-14 * pi);
        CHECK(std::abs(row[2] - 3 / std::cosh(x)) <= 1e-14 * 3);
        CHECK(std::abs(row[3] - row[1]) <= 1e-8 * pi);
        CHECK(std::abs(row[4] - row[2]) <= 1e-8 * 3);
    }
}

TEST_CASE("pendulum: a state in rotation, the exact motion and RK4 agree", "[cli][pendulum]") {
    const Csv csv = samples(
        {"--omega0", "2", "--theta0", "1", "--dtheta0", "5", "--t-end", "10", "--samples", "11"});
    REQUIRE(csv.rows.size() == 11);
    CHECK(csv.rows[0][1] == 1);
    CHECK(csv.rows[0][2] == 5);
    for (const auto& row : csv.rows) {
        CHECK(std::abs(row[3] - row[1]) <= 1e-9 * std::max(pi, std::abs(row[1])));
        CHECK(std::abs(row[4] - row[2]) <= 1e-9 * 5);
    }
    CHECK(csv.rows.back()[1] > 20);  // it turns over and over
}

TEST_CASE("pendulum: bad flags exit 2 naming the flag, with nothing on stdout", "[cli][pendulum]") {
    const std::vector<std::pair<Args, std::string>> cases{
        {{"--energy", "1"}, "--omega0: required"},
        {{"--omega0", "0", "--energy", "1"}, "--omega0: expected a number > 0"},
        {{"--omega0", "nan", "--energy", "1"}, "--omega0: expected a finite number"},
        {{"--omega0", "1e200", "--theta0", "0", "--dtheta0", "1"},
         "--omega0: expected a number > 0"},
        {{"--omega0", "1"}, "--energy: required"},
        {{"--omega0", "1", "--energy", "-1"}, "--energy: expected a number >= 0"},
        {{"--omega0", "1", "--theta0", "0.1"}, "--dtheta0: required with --theta0"},
        {{"--omega0", "1", "--energy", "1", "--dtheta0", "1"}, "--dtheta0: cannot be combined"},
        {{"--omega0", "1", "--energy", "1", "--tol", "2"}, "--tol: expected a number in (0, 1)"},
        {{"--omega0", "1", "--energy", "1", "--t", "1", "--dt", "-1"}, "--dt:"},
        {{"--omega0", "1", "--energy", "1", "--samples", "3"}, "--t-end"},
    };
    for (const auto& [flags, message] : cases) {
        const auto r = pendulum(flags);
        INFO(r.err);
        CHECK(r.status == 2);
        CHECK(r.out.empty());
        CHECK(r.err.find(message) != std::string::npos);
    }
}
