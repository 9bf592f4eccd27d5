// SPDX-License-Identifier: BSD-3-Clause
// tests for src/report/rich_text.cpp: a caption's scripts and equation labels, set for the
// HTML page and for the report PDF alike.
#include <catch2/catch.hpp>

#include <string>

#include "plot/markup.hpp"
#include "report/rich_text.hpp"

namespace report = quartic::report;
namespace plot = quartic::plot;

TEST_CASE("rich text: the paper's equation numbers, counted in its source", "[rich_text]") {
    // The paper numbers its equation environments in order; these two are its Eq. (7), the
    // separatrix's spectrum, and Eq. (3), the backbone form.
    CHECK(report::named_equations("eq. (spectral_sep) and eq:quartic_backbone") ==
          "Eq. (7) and Eq. (3)");
    // Not a label the paper numbers, or inside a word: as written.
    CHECK(report::named_equations("eq. (no_such), freq:spectral_sep") ==
          "eq. (no_such), freq:spectral_sep");
}

TEST_CASE("rich text: scripts as HTML and as Pango markup, every run escaped", "[rich_text]") {
    const std::string text = "Ω_L & e^{Ω0 τ}/2 < c_n, eq. (spectral_sep); single_well";
    CHECK(report::html_rich_text(text) ==
          "Ω<sub>L</sub> &amp; e<sup>Ω0 τ</sup>/2 &lt; c<sub>n</sub>, Eq. (7); single_well");
    const std::string pango = report::pango_rich_text(text, 9);
    CHECK(pango == "Ω" + plot::sub("L", 9) + " &amp; e" + plot::sup("Ω0 τ", 9) + "/2 &lt; c" +
                       plot::sub("n", 9) + ", Eq. (7); single_well");
    CHECK_FALSE(plot::markup_error(pango));
    CHECK(plot::plain_text(pango) == "ΩL & eΩ0 τ/2 < cn, Eq. (7); single_well");
}
