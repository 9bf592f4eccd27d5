// SPDX-License-Identifier: BSD-3-Clause
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "core/elliptic.hpp"
#include "core/error.hpp"
#include "accuracy.hpp"
#include "reference_table.hpp"

using namespace quartic::core;
using quartic::test::ReferenceTable;
using quartic::test::relative_error;
using quartic::test::WorstError;

namespace {
std::string at_row(const ReferenceTable& t, std::size_t i, const char* a, const char* b) {
    return std::string(a) + "=" + t.text(i, a) + " " + b + "=" + t.text(i, b);
}
}  // namespace

TEST_CASE("K and K' match mpmath for k < 1 and k > 1", "[elliptic]") {
    // elliptic.csv: K from k'^2 alone for k < 1 (so k'^2 = 2^-60 is exercised although
    // 1 - 2^-60 rounds to 1), Re K(k) = K(1/k)/k and K'(k) = K(sqrt(1 - 1/k^2))/k for
    // k > 1, the identities R_F(0, -k'^2, k^2) and R_F(0, k^2, 1) stand for.
    const ReferenceTable t("core/elliptic.csv");
    WorstError K, Kp;
    for (std::size_t i = 0; i < t.size(); ++i) {
        const double k2 = t.number(i, "k2"), kp2 = t.number(i, "kp2");
        K.update(relative_error(complete_K(k2, kp2), t.number(i, "K")), at_row(t, i, "k2", "kp2"));
        Kp.update(relative_error(complete_K_prime(k2), t.number(i, "Kprime")),
                  at_row(t, i, "k2", "kp2"));
    }
    INFO("K: " << K.describe() << "; K': " << Kp.describe());
    CHECK(K.value <= 4e-16);
    CHECK(Kp.value <= 4e-16);
}

TEST_CASE("K and K' at the ends of the modulus range", "[elliptic]") {
    constexpr double inf = std::numeric_limits<double>::infinity();
    CHECK(complete_K(1.0, 0.0) == inf);
    CHECK(complete_K_prime(0.0) == inf);
    CHECK(complete_K(0.0, 1.0) == Approx(std::numbers::pi / 2).epsilon(1e-16));
    CHECK(complete_K_prime(1.0) == Approx(std::numbers::pi / 2).epsilon(1e-16));
}

TEST_CASE("incomplete F(phi, k) matches mpmath.ellipf for any real phi", "[elliptic]") {
    const ReferenceTable t("core/ellipf.csv");
    WorstError F;
    for (std::size_t i = 0; i < t.size(); ++i) {
        const double want = t.number(i, "F");
        const double got = incomplete_F(t.number(i, "phi"), t.number(i, "k2"), t.number(i, "kp2"));
        F.update(std::abs(got - want) / std::max(std::abs(want), 1e-300),
                 at_row(t, i, "phi", "kp2"));
    }
    INFO("F: " << F.describe());
    CHECK(F.value <= 1e-15);
}

TEST_CASE("incomplete F at a point (sin, cos) keeps its digits near phi = pi/2", "[elliptic]") {
    // (1, 1e-10) with k'^2 = 2^-36 or 2^-60: F is steep in phi there, and a phi rounded to
    // a double would lose ~1e-6 relative; the point form loses nothing.
    const ReferenceTable t("core/ellipf_at.csv");
    WorstError F;
    for (std::size_t i = 0; i < t.size(); ++i) {
        const double s = t.number(i, "s"), c = t.number(i, "c");
        const double r = std::hypot(s, c);
        const double got = incomplete_F_at(s / r, c / r, t.number(i, "k2"), t.number(i, "kp2"));
        const double want = t.number(i, "F");
        F.update(std::abs(got - want) / std::max(std::abs(want), 1e-300),
                 at_row(t, i, "s", "c") + " kp2=" + t.text(i, "kp2"));
    }
    INFO("F: " << F.describe());
    CHECK(F.value <= 1e-15);
}

TEST_CASE("elliptic integrals refuse moduli outside their domain", "[elliptic]") {
    CHECK_THROWS_AS(complete_K(-0.1, 1.1), DomainError);
    CHECK_THROWS_AS(complete_K(std::nan(""), 0.5), DomainError);
    CHECK_THROWS_AS(complete_K_prime(-1.0), DomainError);
    CHECK_THROWS_AS(incomplete_F(0.3, 2.0, -1.0), DomainError);
    CHECK_THROWS_AS(incomplete_F(INFINITY, 0.5, 0.5), DomainError);
    CHECK_THROWS_WITH(complete_K_prime(-1.0),
                      Catch::Contains("complete_K_prime") && Catch::Contains("-1"));
}
