// SPDX-License-Identifier: BSD-3-Clause
// The JSON writer: 17 significant digits that read back to the same double, null for
// every non-finite number, RFC 8259 string escapes, the layout of dump(), and the shapes
// of the core results (docs/design.md §3).
#include <catch2/catch.hpp>

#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "report/json.hpp"

using quartic::report::dump;
using quartic::report::format_number;
using quartic::report::Json;
using quartic::report::quote;

namespace {

double read_back(const std::string& text) {
    double x = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
    REQUIRE(ec == std::errc());
    REQUIRE(end == text.data() + text.size());
    return x;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST_CASE("format_number: 17 significant digits", "[report][json]") {
    CHECK(format_number(0.1) == "0.10000000000000001");
    CHECK(format_number(1.0 / 3) == "0.33333333333333331");
    CHECK(format_number(1) == "1");
    CHECK(format_number(-2.5) == "-2.5");
    CHECK(format_number(1e300) == "1.0000000000000001e+300");
    CHECK(format_number(0) == "0");
}

TEST_CASE("format_number round-trips every double exactly", "[report][json]") {
    using L = std::numeric_limits<double>;
    const std::vector<double> values = {0.1,
                                        1.0 / 3,
                                        std::numbers::pi,
                                        std::sqrt(2.0),
                                        1e-300,
                                        L::denorm_min(),
                                        L::min(),
                                        -L::min(),
                                        L::max(),
                                        -L::max(),
                                        L::epsilon(),
                                        1 + L::epsilon(),
                                        123456789012345678.0,
                                        -0.0,
                                        5e-324 * 3,
                                        0.30000000000000004};
    for (const double x : values) {
        INFO(format_number(x));
        CHECK(same_bits(read_back(format_number(x)), x));
    }
    // A sweep over many magnitudes and mantissas.
    double x = 1.2345678901234567e-250;
    for (int i = 0; i < 2000; ++i, x *= -1.3371337133713371) {
        INFO(format_number(x));
        CHECK(same_bits(read_back(format_number(x)), x));
    }
}

TEST_CASE("non-finite numbers are written as null", "[report][json]") {
    using L = std::numeric_limits<double>;
    CHECK(format_number(L::quiet_NaN()) == "null");
    CHECK(format_number(-L::quiet_NaN()) == "null");
    CHECK(format_number(L::infinity()) == "null");
    CHECK(format_number(-L::infinity()) == "null");
    const Json doc = Json::object({{"a", L::quiet_NaN()}, {"b", L::infinity()}, {"c", 1.5}});
    CHECK(dump(doc) == R"({"a": null, "b": null, "c": 1.5})");
}

TEST_CASE("strings are escaped per RFC 8259", "[report][json]") {
    CHECK(quote("plain") == R"("plain")");
    CHECK(quote("a\"b") == R"("a\"b")");
    CHECK(quote("back\\slash") == R"("back\\slash")");
    CHECK(quote("\n\r\t\b\f") == R"("\n\r\t\b\f")");
    CHECK(quote(std::string("\x01\x1f", 2)) == R"("\u0001\u001f")");
    CHECK(quote(std::string("nul\0byte", 8)) == R"("nul\u0000byte")");
    CHECK(quote("/ and \x7f stay") == "\"/ and \x7f stay\"");
    CHECK(quote("Ω₀ = √2") == "\"Ω₀ = √2\"");  // UTF-8 passes unchanged
    const Json doc = Json::object({{"key \"q\"", "line\nbreak"}});
    CHECK(dump(doc) == R"({"key \"q\"": "line\nbreak"})");
}

TEST_CASE("scalars of every kind", "[report][json]") {
    CHECK(dump(Json()) == "null");
    CHECK(dump(Json(nullptr)) == "null");
    CHECK(dump(Json(true)) == "true");
    CHECK(dump(Json(false)) == "false");
    CHECK(dump(Json(42)) == "42");
    CHECK(dump(Json(-7L)) == "-7");
    CHECK(dump(Json(std::numeric_limits<std::int64_t>::max())) == "9223372036854775807");
    CHECK(dump(Json(2.0)) == "2");
    CHECK(dump(Json("text")) == R"("text")");
    CHECK(dump(Json(std::string_view("view"))) == R"("view")");
}

TEST_CASE("dump: scalar-only containers inline, nested ones one member a line", "[report][json]") {
    CHECK(dump(Json::array()) == "[]");
    CHECK(dump(Json::object()) == "{}");
    CHECK(dump(Json::array({1, 2.5, "x", nullptr})) == R"([1, 2.5, "x", null])");

    Json doc = Json::object({{"name", "q"}, {"list", Json::array()}});
    doc.set("list", Json::array({Json::object({{"n", 1}}), Json::object({{"n", 3}})}));
    doc.set("empty", Json::array());
    CHECK(dump(doc) ==
          "{\n"
          "  \"name\": \"q\",\n"
          "  \"list\": [\n"
          "    {\"n\": 1},\n"
          "    {\"n\": 3}\n"
          "  ],\n"
          "  \"empty\": []\n"
          "}");
    CHECK(dump(Json::array({Json::array({1})}), 4) == "[\n    [1]\n]");
}

TEST_CASE("objects keep insertion order, set replaces, misuse throws", "[report][json]") {
    Json doc = Json::object({{"b", 1}, {"a", 2}});
    doc.set("b", 3).set("c", 4);
    CHECK(dump(doc) == R"({"b": 3, "a": 2, "c": 4})");
    REQUIRE(doc.find("a") != nullptr);
    CHECK(dump(*doc.find("a")) == "2");
    CHECK(doc.find("z") == nullptr);
    CHECK(Json(1).find("a") == nullptr);
    Json list = Json::array();
    list.push_back(1).push_back("two");
    CHECK(dump(list) == R"([1, "two"])");
    CHECK_THROWS_AS(doc.push_back(1), std::logic_error);
    CHECK_THROWS_AS(list.set("k", 1), std::logic_error);
    CHECK(Json().is_null());
    CHECK_FALSE(Json(0).is_null());
}

TEST_CASE("harmonics as {n, kind, coefficient}", "[report][json]") {
    namespace core = quartic::core;
    const std::vector<core::Harmonic> hs = {{1, core::Kind::cos, 0.5}, {3, core::Kind::sin, 0.1}};
    CHECK(dump(quartic::report::harmonics_json(hs)) ==
          "[\n"
          "  {\"n\": 1, \"kind\": \"cos\", \"coefficient\": 0.5},\n"
          "  {\"n\": 3, \"kind\": \"sin\", \"coefficient\": 0.10000000000000001}\n"
          "]");
    CHECK(dump(quartic::report::harmonics_json({})) == "[]");
}

TEST_CASE("spectral parameters: every field, non-finite as null", "[report][json]") {
    namespace core = quartic::core;
    core::SpectralParams p;
    p.kind = {{1, -1}, 1, core::Regime::separatrix};
    p.A0 = -1;
    p.A1 = 2;
    p.A2 = 0;
    p.zeta = 1;
    p.Omega_L = std::sqrt(2.0);
    p.k = 1;
    p.T = std::numeric_limits<double>::infinity();
    p.Omega0 = 0;
    p.kappa = std::numbers::pi / 2;
    p.dc = 0;
    CHECK(dump(quartic::report::spectral_params_json(p, {})) ==
          "{\n"
          "  \"archetype\": {\"sigma\": 1, \"gamma\": -1},\n"
          "  \"class\": 1,\n"
          "  \"regime\": \"separatrix\",\n"
          "  \"A0\": -1,\n"
          "  \"A1\": 2,\n"
          "  \"A2\": 0,\n"
          "  \"zeta\": 1,\n"
          "  \"Omega_L\": 1.4142135623730951,\n"
          "  \"k\": 1,\n"
          "  \"T\": null,\n"
          "  \"Omega0\": 0,\n"
          "  \"kappa\": 1.5707963267948966,\n"
          "  \"dc\": 0,\n"
          "  \"harmonics\": []\n"
          "}");
}

TEST_CASE("spectral parameters of unbound motion: no spectrum", "[report][json]") {
    namespace core = quartic::core;
    core::SpectralParams p;
    p.kind = {{-1, 1}, 2, core::Regime::unbound};
    p.A0 = 1;
    p.A1 = std::nan("");
    p.A2 = std::nan("");
    p.zeta = 1;
    // Finite leftovers must not leak into the fields that describe a motion.
    p.Omega_L = 1;
    p.k = 0.5;
    p.T = 3;
    p.Omega0 = 2;
    p.kappa = 1;
    p.dc = 0;
    const std::vector<core::Harmonic> hs = {{1, core::Kind::sin, 0.5}};
    CHECK(dump(quartic::report::spectral_params_json(p, hs)) ==
          "{\n"
          "  \"archetype\": {\"sigma\": -1, \"gamma\": 1},\n"
          "  \"class\": null,\n"
          "  \"regime\": \"unbound\",\n"
          "  \"A0\": 1,\n"
          "  \"A1\": null,\n"
          "  \"A2\": null,\n"
          "  \"zeta\": 1,\n"
          "  \"Omega_L\": null,\n"
          "  \"k\": null,\n"
          "  \"T\": null,\n"
          "  \"Omega0\": null,\n"
          "  \"kappa\": null,\n"
          "  \"dc\": null,\n"
          "  \"harmonics\": []\n"
          "}");
}
