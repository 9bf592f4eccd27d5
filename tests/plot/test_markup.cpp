// SPDX-License-Identifier: BSD-3-Clause
#include <catch2/catch.hpp>

#include "plot/error.hpp"
#include "plot/markup.hpp"

using namespace quartic::plot;

TEST_CASE("escape_markup protects the five markup characters", "[markup]") {
    CHECK(escape_markup("a < b & c > \"d\" 'e'") ==
          "a &lt; b &amp; c &gt; &quot;d&quot; &apos;e&apos;");
    CHECK(escape_markup("σ = 1") == "σ = 1");
    CHECK_FALSE(markup_error(escape_markup("<not a tag> & more")));
}

TEST_CASE("sup and sub are rise spans scaled by the font size", "[markup]") {
    // 0.4 em up and 0.2 em down: 4 pt and -2 pt at 10 pt.
    CHECK(sup("4", 10) == "<span rise='4.00pt' size='smaller'>4</span>");
    CHECK(sub("0", 10) == "<span rise='-2.00pt' size='smaller'>0</span>");
    CHECK(sup("2", 12) == "<span rise='4.80pt' size='smaller'>2</span>");
    CHECK_FALSE(markup_error("Ω" + sub("0") + " = √2"));
    CHECK(italic("σ") == "<i>σ</i>");
}

TEST_CASE("with_minus_signs replaces hyphens that start numbers", "[markup]") {
    CHECK(with_minus_signs("(-1, +1)") == "(\u22121, +1)");
    CHECK(with_minus_signs("-0.5 and -.5") == "\u22120.5 and \u2212.5");
    CHECK(with_minus_signs("well-known x-1") == "well-known x\u22121");
    CHECK(with_minus_signs("a - b") == "a - b");
}

TEST_CASE("markup_error explains invalid markup", "[markup]") {
    CHECK_FALSE(markup_error("<i>ε</i> = 0.5"));
    CHECK_FALSE(markup_error(""));
    REQUIRE(markup_error("<i>ε = 0.5"));
    CHECK_FALSE(markup_error("<i>ε = 0.5")->empty());
    CHECK(markup_error("<span rise='0.4em'>x</span>"));  // em is not a unit Pango takes here
    CHECK(markup_error("a & b"));
}

TEST_CASE("plain_text: the text of markup on one line, entities resolved") {
    CHECK(plain_text("<i>ε</i> = &lt;½&gt;") == "ε = <½>");
    CHECK(plain_text("τ* = κ/Ω\n= 1.4") == "τ* = κ/Ω = 1.4");  // a wrapped note
    CHECK_THROWS_AS(plain_text("<i>open"), Error);
}

TEST_CASE("script_runs: TeX's sub- and superscripts in plain text, names left alone", "[markup]") {
    using R = std::vector<ScriptRun>;
    const auto none = [](const char* t) { return ScriptRun{t, Script::none}; };
    const auto sub = [](const char* t) { return ScriptRun{t, Script::sub}; };
    const auto sup = [](const char* t) { return ScriptRun{t, Script::sup}; };
    // A `_` after a lone letter lowers the letters and digits after it.
    CHECK(script_runs("τ* = κ/Ω_L (dashed)") == R{none("τ* = κ/Ω"), sub("L"), none(" (dashed)")});
    CHECK(script_runs("|c_n|, |s_n|") ==
          R{none("|c"), sub("n"), none("|, |s"), sub("n"), none("|")});
    CHECK(script_runs("ω_s/Ω0") == R{none("ω"), sub("s"), none("/Ω0")});
    CHECK(script_runs("R_exactᵀ R_rk4") == R{none("R"), sub("exact"), none("ᵀ R"), sub("rk4")});
    // Braces hold the whole script; `^` after any character.
    CHECK(script_runs("e^{Ω0 τ}/2") == R{none("e"), sup("Ω0 τ"), none("/2")});
    CHECK(script_runs("e^{−nΩ0τ*}") == R{none("e"), sup("−nΩ0τ*")});
    CHECK(script_runs("x_{n+1}^2") == R{none("x"), sub("n+1"), sup("2")});
    CHECK(script_runs("a^{b{c}d}") == R{none("a"), sup("b{c}d")});
    // Names, and marks with nothing to raise or lower, are text as written.
    for (const char* same :
         {"single_well (+1, +1)", "double_well_inside", "eq. (spectral_sep)", "a _b", "x_ y",
          "x_{}", "e^{unclosed", "^2 first", "a ^ b", "x__y", "snake_case_name", "", "_", "^"})
        CHECK(script_runs(same) == (std::string(same).empty() ? R{} : R{none(same)}));
    CHECK(script_runs("x_n_m") == R{none("x"), sub("n"), none("_m")});  // no script on a script
}
