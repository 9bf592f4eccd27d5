// SPDX-License-Identifier: BSD-3-Clause
// quartic-report params against closed forms the core does not produce: the harmonic
// archetype (eq:simple_harmonic_sols), the lemniscatic (+1,0) case where k = 1/sqrt(2)
// and K(1/sqrt 2) = Γ(1/4)²/(4 sqrt π), the (+1,-1) separatrix, the turning points
// sqrt(A1), sqrt(A2) of eq:roots_backbone that the series must sum to, and the scalings
// of eq:nontrivial_scaling.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>
#include <tuple>
#include <vector>

#include <boost/math/quadrature/tanh_sinh.hpp>

#include "output_reader.hpp"
#include "run_binary.hpp"

namespace {

using namespace quartic::cli::test;
using Args = std::vector<std::string>;
using std::numbers::pi;

YAML::Node params_json(const Args& flags) {
    Args args = {"params"};
    args.insert(args.end(), flags.begin(), flags.end());
    const auto r = run(args);
    INFO("stderr: " << r.err);
    REQUIRE(r.status == 0);
    REQUIRE(r.err.empty());
    REQUIRE(r.out.ends_with("}\n"));
    return parse_json(r.out);
}

YAML::Node backbone(int sigma, int gamma, const std::string& eps, Args extra = {}) {
    Args flags = {"--sigma", std::to_string(sigma), "--gamma", std::to_string(gamma), "--epsilon",
                  eps};
    flags.insert(flags.end(), extra.begin(), extra.end());
    return params_json(flags);
}

// |got - want| <= rel |want|
bool near(double got, double want, double rel) {
    return std::abs(got - want) <= rel * std::abs(want);
}

std::vector<int> orders(const YAML::Node& harmonics) {
    std::vector<int> ns;
    for (const auto& h : harmonics) ns.push_back(static_cast<int>(integer(h["n"])));
    return ns;
}

// Σ w(n) c_n over the listed harmonics.
template <class Weight>
double weighted_sum(const YAML::Node& harmonics, Weight w) {
    double sum = 0;
    for (const auto& h : harmonics)
        sum += w(static_cast<int>(integer(h["n"]))) * number(h["coefficient"]);
    return sum;
}

}  // namespace

TEST_CASE("params prints every field of docs/design.md §3, in order", "[cli][params]") {
    const auto j = backbone(1, 1, "0.3");
    REQUIRE(j.IsMap());
    std::vector<std::string> keys;
    for (const auto& kv : j) keys.push_back(kv.first.Scalar());
    CHECK(keys == std::vector<std::string>{"archetype", "class", "regime", "A0", "A1", "A2", "zeta",
                                           "Omega_L", "k", "T", "period", "Omega0", "kappa",
                                           "tau_star", "dc", "harmonics"});
    CHECK(integer(j["archetype"]["sigma"]) == 1);
    CHECK(integer(j["archetype"]["gamma"]) == 1);
    CHECK(integer(j["class"]) == 1);
    CHECK(string(j["regime"]) == "odd");
    for (const char* key : {"A0", "A1", "A2", "zeta", "Omega_L", "k", "T", "period", "Omega0",
                            "kappa", "tau_star", "dc"})
        CHECK_NOTHROW(number(j[key]));
    for (const auto& h : j["harmonics"]) {
        CHECK(integer(h["n"]) >= 1);
        CHECK(string(h["kind"]) == "cos");
        CHECK_NOTHROW(number(h["coefficient"]));
    }
}

TEST_CASE("params: harmonic archetype (0,+1)", "[cli][params]") {
    // q = sqrt(ε) cos(sqrt 2 τ): Ω0 = sqrt 2, T = π sqrt 2, one cosine harmonic.
    const auto j = backbone(0, 1, "0.7");
    CHECK(integer(j["class"]) == 0);
    CHECK(string(j["regime"]) == "harmonic");
    CHECK(near(number(j["Omega0"]), std::sqrt(2.0), 4e-16));
    CHECK(near(number(j["T"]), pi * std::sqrt(2.0), 4e-16));
    CHECK(number(j["dc"]) == 0);
    CHECK(is_null(j["tau_star"]));  // cos → cosh: no singularity at finite imaginary time
    REQUIRE(j["harmonics"].size() == 1);
    CHECK(integer(j["harmonics"][0]["n"]) == 1);
    CHECK(string(j["harmonics"][0]["kind"]) == "cos");
    CHECK(near(number(j["harmonics"][0]["coefficient"]), std::sqrt(0.7), 4e-16));
}

TEST_CASE("params: harmonic archetype in physical units", "[cli][params]") {
    // U = 2 x²: x = sqrt(E/2) cos(2t), Ω0 = sqrt(2 c2) = 2, T = π.
    const auto j = params_json({"--c4", "0", "--c2", "2", "--energy", "3"});
    CHECK(string(j["regime"]) == "harmonic");
    CHECK(near(number(j["Omega0"]), 2.0, 4e-16));
    CHECK(near(number(j["T"]), pi, 4e-16));
    REQUIRE(j["harmonics"].size() == 1);
    CHECK(near(number(j["harmonics"][0]["coefficient"]), std::sqrt(1.5), 4e-16));
}

TEST_CASE("params: (+1,0) is lemniscatic, k = 1/sqrt 2", "[cli][params]") {
    // ε = 1/2: A1 = 1, A2 = -1, ζ = 1, Ω_L = sqrt 2, T = 4K(1/sqrt 2)/sqrt 2, κ = K'(k) = K(k),
    // so κ n Ω0/Ω_L = n π/2 and c_n = 2Ω0/cosh(n π/2).
    const double K = std::pow(std::tgamma(0.25), 2) / (4 * std::sqrt(pi));
    const double T = 4 * K / std::sqrt(2.0);
    const double Omega0 = 2 * pi / T;
    const auto j = backbone(1, 0, "0.5");
    CHECK(string(j["regime"]) == "odd");
    CHECK(near(number(j["A0"]), -1.0, 0));
    CHECK(near(number(j["A1"]), 1.0, 4e-16));
    CHECK(near(number(j["A2"]), -1.0, 4e-16));
    CHECK(near(number(j["zeta"]), 1.0, 0));
    CHECK(near(number(j["Omega_L"]), std::sqrt(2.0), 4e-16));
    CHECK(near(number(j["k"]), 1 / std::sqrt(2.0), 4e-16));
    CHECK(near(number(j["T"]), T, 1e-15));
    CHECK(near(number(j["Omega0"]), Omega0, 1e-15));
    CHECK(near(number(j["kappa"]), K, 1e-15));
    // The image sqrt(A1) nc(Ω_L τ, 1/sqrt 2) runs away at τ* = κ/Ω_L = K/sqrt 2.
    CHECK(near(number(j["tau_star"]), K / std::sqrt(2.0), 1e-15));
    CHECK(number(j["dc"]) == 0);

    const auto hs = j["harmonics"];
    // c_n / c_1 = cosh(π/2)/cosh(nπ/2) >= 1e-16 for odd n <= 23 (by a factor 10 at n = 23,
    // and 0.44 at n = 25).
    CHECK(orders(hs) == std::vector<int>{1, 3, 5, 7, 9, 11, 13, 15, 17, 19, 21, 23});
    for (const auto& h : hs) {
        const int n = static_cast<int>(integer(h["n"]));
        CHECK(string(h["kind"]) == "cos");
        // The exponent n π/2 carries the relative error of κΩ0/Ω_L times n.
        CHECK(near(number(h["coefficient"]), 2 * Omega0 / std::cosh(n * pi / 2), 1e-15 * (1 + n)));
    }
    CHECK(near(weighted_sum(hs, [](int) { return 1.0; }), 1.0, 1e-15));  // q(0) = sqrt A1

    // Another energy, the same modulus.
    CHECK(near(number(backbone(1, 0, "3")["k"]), 1 / std::sqrt(2.0), 4e-16));
}

TEST_CASE("params: --tol truncates where the closed-form coefficients fall below it",
          "[cli][params]") {
    CHECK(orders(backbone(1, 0, "0.5", {"--tol", "1e-3"})["harmonics"]) ==
          std::vector<int>{1, 3, 5});
    CHECK(orders(backbone(1, 0, "0.5", {"--tol", "1e-10"})["harmonics"]) ==
          std::vector<int>{1, 3, 5, 7, 9, 11, 13, 15});
}

TEST_CASE("params: the (+1,-1) separatrix at ε = 0", "[cli][params]") {
    // q = sqrt 2 sech(sqrt 2 τ): A1 = 2, A2 = 0, Ω_L = sqrt 2, k = 1, T infinite (null),
    // κ = K'(1) = π/2, no discrete harmonics.
    const auto j = backbone(1, -1, "0");
    CHECK(string(j["regime"]) == "separatrix");
    CHECK(integer(j["class"]) == 1);
    CHECK(is_null(j["T"]));
    CHECK(number(j["Omega0"]) == 0);
    CHECK(near(number(j["A1"]), 2.0, 4e-16));
    CHECK(number(j["A2"]) == 0);
    CHECK(near(number(j["Omega_L"]), std::sqrt(2.0), 4e-16));
    CHECK(near(number(j["k"]), 1.0, 4e-16));
    CHECK(near(number(j["kappa"]), pi / 2, 4e-16));
    // sqrt 2 sech(sqrt 2 τ) → sqrt 2 sec(sqrt 2 τ): the pole at π/(2 sqrt 2).
    CHECK(near(number(j["tau_star"]), pi / (2 * std::sqrt(2.0)), 4e-16));
    CHECK(j["harmonics"].IsSequence());
    CHECK(j["harmonics"].size() == 0);
}

TEST_CASE("params: unbound motion prints nulls and no harmonics", "[cli][params]") {
    for (const auto& [sigma, gamma, eps] :
         std::vector<std::tuple<int, int, std::string>>{{-1, 1, "0.7"},
                                                        {-1, 1, "-0.1"},
                                                        {0, -1, "1"},
                                                        {-1, -1, "2"},
                                                        {-1, 0, "0.1"},
                                                        {0, 0, "0.5"}}) {
        INFO("(" << sigma << "," << gamma << ") at " << eps);
        const auto j = backbone(sigma, gamma, eps);
        CHECK(string(j["regime"]) == "unbound");
        CHECK(integer(j["archetype"]["sigma"]) == sigma);
        CHECK(integer(j["archetype"]["gamma"]) == gamma);
        for (const char* key :
             {"class", "Omega_L", "k", "T", "period", "Omega0", "kappa", "tau_star", "dc"})
            CHECK(is_null(j[key]));
        CHECK(j["harmonics"].IsSequence());
        CHECK(j["harmonics"].size() == 0);
    }
}

TEST_CASE("params: the resting state at the bottom of a (+1,-1) well", "[cli][params]") {
    const auto j = backbone(1, -1, "-0.5");
    CHECK(string(j["regime"]) == "equilibrium");
    CHECK(is_null(j["tau_star"]));
    CHECK(j["harmonics"].IsSequence());
    CHECK(j["harmonics"].size() == 0);
}

TEST_CASE("params: the series sums to the turning points of eq:roots_backbone", "[cli][params]") {
    SECTION("(+1,-1) trapped, k > 1: even cosines and a DC term") {
        // A1,2 = 1 ± sqrt(1 + 2ε): q(0) = sqrt A1, q(T/4) = sqrt A2.
        const double eps = -0.3, root = std::sqrt(1 + 2 * eps);
        const auto j = backbone(1, -1, "-0.3");
        CHECK(string(j["regime"]) == "even_dc");
        CHECK(number(j["k"]) > 1);
        const double dc = number(j["dc"]);
        CHECK(dc > 0);
        for (const int n : orders(j["harmonics"])) CHECK(n % 2 == 0);
        const auto hs = j["harmonics"];
        CHECK(near(dc + weighted_sum(hs, [](int) { return 1.0; }), std::sqrt(1 + root), 1e-15));
        CHECK(near(dc + weighted_sum(hs, [](int n) { return (n / 2) % 2 ? -1.0 : 1.0; }),
                   std::sqrt(1 - root), 1e-14));
    }
    SECTION("(+1,-1) above the barrier and (+1,+1): odd cosines") {
        CHECK(near(weighted_sum(backbone(1, -1, "0.3")["harmonics"], [](int) { return 1.0; }),
                   std::sqrt(1 + std::sqrt(1.6)), 1e-15));
        const auto j = backbone(1, 1, "0.3");
        for (const int n : orders(j["harmonics"])) CHECK(n % 2 == 1);
        CHECK(near(weighted_sum(j["harmonics"], [](int) { return 1.0; }),
                   std::sqrt(std::sqrt(1.6) - 1), 1e-15));
    }
    SECTION("(-1,+1), class 2: odd sines from (0, sqrt(2ε))") {
        const auto j = backbone(-1, 1, "0.3");
        CHECK(integer(j["class"]) == 2);
        CHECK(string(j["regime"]) == "odd");
        const double Omega0 = number(j["Omega0"]);
        for (const auto& h : j["harmonics"]) CHECK(string(h["kind"]) == "sin");
        // q(T/4) = sqrt A1 = sqrt(1 - sqrt(1 - 2ε)), q'(0) = sqrt(2ε). The weights n of
        // q'(0) amplify the round-off of the high harmonics (each ~n 1e-16 relative, from
        // the exponent n κΩ0/Ω_L): a few 1e-16 more than the plain sum.
        CHECK(near(weighted_sum(j["harmonics"], [](int n) { return (n / 2) % 2 ? -1.0 : 1.0; }),
                   std::sqrt(1 - std::sqrt(0.4)), 1e-15));
        CHECK(near(weighted_sum(j["harmonics"], [&](int n) { return n * Omega0; }), std::sqrt(0.6),
                   3e-15));
    }
}

TEST_CASE("params: physical units follow eq:nontrivial_scaling", "[cli][params]") {
    // U = 2x^4 + 3x²: λ = sqrt 3, ξ = 2/sqrt 3, ν = ξ²/λ² = 4/9. E = 0.9 is ε = 0.4.
    const double lambda = std::sqrt(3.0), xi = 2 / std::sqrt(3.0);
    const auto phys = params_json({"--c4", "2", "--c2", "3", "--energy", "0.9"});
    const auto bb = backbone(1, 1, "0.4");
    CHECK(near(number(phys["T"]) * lambda, number(bb["T"]), 1e-15));
    CHECK(near(number(phys["Omega0"]) / lambda, number(bb["Omega0"]), 1e-15));
    CHECK(near(number(phys["A1"]) * xi * xi, number(bb["A1"]), 1e-15));
    CHECK(near(number(phys["k"]), number(bb["k"]), 1e-15));
    CHECK(near(number(phys["tau_star"]) * lambda, number(bb["tau_star"]), 1e-15));
    CHECK(near(number(phys["zeta"]), 2.0, 4e-16));  // sqrt(2|c4|)
    REQUIRE(phys["harmonics"].size() == bb["harmonics"].size());
    for (std::size_t i = 0; i < bb["harmonics"].size(); ++i)
        CHECK(near(number(phys["harmonics"][i]["coefficient"]) * xi,
                   number(bb["harmonics"][i]["coefficient"]), 1e-14));
}

TEST_CASE("params: numbers carry 17 significant digits", "[cli][params]") {
    const auto r = run({"params", "--sigma", "1", "--gamma", "0", "--epsilon", "0.5"});
    REQUIRE(r.status == 0);
    // Ω_L = sqrt 2 printed with "{:.17g}".
    CHECK(r.out.find("\"Omega_L\": 1.4142135623730951") != std::string::npos);
    CHECK(r.out.find("nan") == std::string::npos);
    CHECK(r.out.find("inf") == std::string::npos);
}

namespace {

// ∫ dx/v from lo to hi with v² = c (x - lo)(hi - x) g(x), by tanh-sinh on [-1, 1]
// (x = (lo + hi)/2 + half u), the distances to the singular ends taken from the rule's
// complement argument so that no cancellation enters there: the time of flight dt = dx/v.
template <class G>
double flight_time(double lo, double hi, double c, G g) {
    const double half = (hi - lo) / 2;
    const auto f = [&](double, double uc) {
        // uc: 1 - u on the right half (u >= 0), -(1 + u) on the left one (Boost's
        // convention), so that x - lo = half (1 + u) and hi - x = half (1 - u) come exact.
        const double right = uc >= 0 ? uc : 2 + uc, left = uc >= 0 ? 2 - uc : -uc;
        const double x = uc >= 0 ? hi - half * right : lo + half * left;
        return half / std::sqrt(c * (half * left) * (half * right) * g(x));
    };
    return boost::math::quadrature::tanh_sinh<double>().integrate(f, 1e-15);
}

}  // namespace

TEST_CASE("params: period is the motion's own period, T the clock of the series", "[cli][params]") {
    SECTION("(+1,-1) in one well: period = T/2 (only even harmonics)") {
        // v² = 2E - 2U = 2 c4 (A1 - x²)(x² - A2) between sqrt A2 and sqrt A1, with
        // A1,2 = (-c2 ± sqrt(c2² + 4 c4 E))/(2 c4) (eq:roots_physical), there and back.
        struct Case {
            std::string c4, c2, E;
        };
        for (const Case& c :
             {Case{"0.5", "-1", "-0.3"}, Case{"0.5", "-1", "-0.49"}, Case{"0.5", "-1", "-0.001"},
              Case{"0.25", "-1", "-0.5"}, Case{"3", "-2", "-0.1"}}) {
            INFO("c4 = " << c.c4 << ", c2 = " << c.c2 << ", E = " << c.E);
            const double c4 = std::stod(c.c4), c2 = std::stod(c.c2), E = std::stod(c.E);
            const double r = std::sqrt(c2 * c2 + 4 * c4 * E);
            const double A1 = (-c2 + r) / (2 * c4), A2 = 2 * E / (c2 - r);
            const double a1 = std::sqrt(A1), a2 = std::sqrt(A2);
            const double want =
                2 * flight_time(a2, a1, 2 * c4, [&](double x) { return (x + a1) * (x + a2); });
            const auto j = params_json({"--c4", c.c4, "--c2", c.c2, "--energy", c.E});
            CHECK(string(j["regime"]) == "even_dc");
            CHECK(near(number(j["period"]), want, 1e-14));
            CHECK(number(j["T"]) == 2 * number(j["period"]));
        }
    }
    SECTION("every other periodic regime: period = T") {
        // (+1,+1), (+1,0), (+1,-1) over the barrier: v² = 2 c4 (A1 - x²)(x² - A2), A2 < 0;
        // (-1,+1): v² = 2|c4| (A1 - x²)(A2 - x²), A2 > A1. Four quarter swings from 0.
        for (const auto& [sigma, gamma, eps] : std::vector<std::tuple<int, int, double>>{
                 {1, 1, 0.3}, {1, 0, 0.5}, {1, -1, 0.3}, {-1, 1, 0.3}, {-1, 1, 0.49}}) {
            INFO("(" << sigma << "," << gamma << ") at " << eps);
            const double g = gamma, d = std::sqrt(g * g + 2 * sigma * eps);
            // eq:roots_backbone: A1,2 = (-γ ± d)/σ, the smaller root from A1 A2 = -2ε/σ.
            const double A1 = sigma > 0 ? (-g + d) : (g - d), A2 = sigma > 0 ? -(g + d) : (g + d);
            const double a1 = std::sqrt(A1);
            const double want = 4 * flight_time(0.0, a1, 1.0, [&](double x) {
                                    return (x + a1) * std::abs(x * x - A2) / x;
                                });
            const auto j = backbone(sigma, gamma, std::to_string(eps));
            CHECK(string(j["regime"]) == "odd");
            CHECK(near(number(j["period"]), want, 1e-14));
            CHECK(number(j["period"]) == number(j["T"]));
        }
        const auto h = backbone(0, 1, "0.7");  // T = 2π/sqrt2
        CHECK(near(number(h["period"]), pi * std::sqrt(2.0), 4e-16));
    }
    SECTION("no period at a separatrix, a rest or a runaway (null, as T)") {
        for (const auto& [sigma, gamma, eps] : std::vector<std::tuple<int, int, std::string>>{
                 {1, -1, "0"}, {-1, 1, "0.5"}, {1, -1, "-0.5"}, {1, 1, "0"}, {-1, 1, "0.7"}}) {
            INFO("(" << sigma << "," << gamma << ") at " << eps);
            const auto j = backbone(sigma, gamma, eps);
            CHECK(is_null(j["period"]));
            CHECK(is_null(j["T"]));
        }
    }
}

TEST_CASE("params: no harmonics is [] in every regime, the regime says why", "[cli][params]") {
    for (const auto& [sigma, gamma, eps, regime] :
         std::vector<std::tuple<int, int, std::string, std::string>>{{1, -1, "0", "separatrix"},
                                                                     {-1, 1, "0.5", "separatrix"},
                                                                     {1, -1, "-0.5", "equilibrium"},
                                                                     {1, 0, "0", "equilibrium"},
                                                                     {-1, 1, "0.7", "unbound"},
                                                                     {0, -1, "1", "unbound"},
                                                                     {0, 0, "0.5", "unbound"}}) {
        INFO("(" << sigma << "," << gamma << ") at " << eps);
        const auto j = backbone(sigma, gamma, eps);
        CHECK(string(j["regime"]) == regime);
        CHECK(j["harmonics"].IsSequence());
        CHECK(j["harmonics"].size() == 0);
    }
}

TEST_CASE("params: the pure quartic at rest is an equilibrium like every other rest state",
          "[cli][params]") {
    // U = c4 x^4 at E = 0 rests at x = 0; its fields are those of the (+1,+1) origin:
    // no time scale, so Omega_L, k, T, period, Omega0, kappa, tau_star are null.
    const auto quartic = params_json({"--c4", "1", "--c2", "0", "--energy", "0"});
    const auto other = params_json({"--c4", "1", "--c2", "1", "--energy", "0"});
    CHECK(string(quartic["regime"]) == "equilibrium");
    for (const char* key : {"Omega_L", "k", "T", "period", "Omega0", "kappa", "tau_star"}) {
        INFO(key);
        CHECK(is_null(quartic[key]));
        CHECK(is_null(other[key]));
    }
    CHECK(number(quartic["dc"]) == 0);
    CHECK(quartic["harmonics"].size() == 0);
}

TEST_CASE("params and solve refuse a bound motion whose parameters overflow", "[cli][params]") {
    // c4 = 1e308: A0 = -2 c4 and ζ = sqrt(2|c4|)² leave the doubles; the motion is bound
    // (E > 0 over the (+1,-1) barrier), so nothing may be printed as null.
    const Args eq = {"--c4", "1e308", "--c2", "-1e308", "--energy", "1e308"};
    for (const std::string sub : {"params", "solve"}) {
        Args args = {sub};
        args.insert(args.end(), eq.begin(), eq.end());
        if (sub == "solve") args.insert(args.end(), {"--t", "0,1"});
        const auto r = run(args);
        INFO(sub << " stderr: " << r.err);
        CHECK(r.status == 2);
        CHECK(r.out.empty());
        CHECK(lines(r.err).size() == 1);
        CHECK(r.err.find("--c4") != std::string::npos);
        CHECK(r.err.find("overflow") != std::string::npos);
    }
}

TEST_CASE("params: a bound motion never prints null where its regime has a value",
          "[cli][params]") {
    const std::vector<Args> cases = {
        {"--c4", "1e308", "--c2", "1", "--energy", "1"},
        {"--c4", "1e300", "--c2", "1e300", "--energy", "1e300"},
        {"--c4", "1e-300", "--c2", "1e-300", "--energy", "1e300"},
        {"--c4", "8.9e307", "--c2", "-1", "--energy", "1e308"},
        {"--c4", "1", "--c2", "-1e154", "--energy", "1"},
        {"--c4", "-1e-300", "--c2", "1e300", "--energy", "1e300"},
    };
    for (const Args& eq : cases) {
        Args args = {"params"};
        args.insert(args.end(), eq.begin(), eq.end());
        std::string text;
        for (const auto& a : args) text += a + " ";
        INFO(text);
        const auto r = run(args);
        INFO("stderr: " << r.err);
        if (r.status != 0) {
            CHECK(r.status == 2);
            CHECK(lines(r.err).size() == 1);
            continue;
        }
        const auto j = parse_json(r.out);
        const std::string regime = string(j["regime"]);
        INFO(regime);
        const bool periodic = regime == "odd" || regime == "even_dc";
        if (!periodic && regime != "separatrix") continue;
        for (const char* key :
             {"A0", "A1", "A2", "zeta", "Omega_L", "k", "Omega0", "kappa", "tau_star", "dc"}) {
            INFO(key);
            CHECK_NOTHROW(number(j[key]));
        }
        if (periodic) {
            CHECK_NOTHROW(number(j["T"]));
            CHECK_NOTHROW(number(j["period"]));
            CHECK(j["harmonics"].size() > 0);
        }
    }
}
