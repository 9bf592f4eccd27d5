// SPDX-License-Identifier: BSD-3-Clause
// Extreme but valid bodies and rows (issue 21, items 5 and 6; docs/design.md §2): what
// `check` accepts, `run` renders, whatever the body's size in SI units; what the program
// cannot compute, both refuse alike with exit 2 at FILE:LINE:COL and no file written.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "run_binary.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using quartic::cli::test::lines;
using quartic::cli::test::run;
using quartic::cli::test::without_layout_warnings;
using quartic::test::TempDir;

namespace {

// A small attitude figure of one body (two panels, a short ω row).
std::string attitude(const std::string& body) {
    return "kind: attitude\ntitle: extreme\nsize: [6, 3]\ndpi: 40\nframes: 2\nsamples: 40\n"
           "bodies:\n  - " +
           body + "\n";
}

std::string polhodes(const std::string& body) {
    return "kind: polhodes\ntitle: extreme\nsize: [6, 3]\ndpi: 40\ncount: 2\nsamples: 60\n"
           "bodies:\n  - " +
           body + "\n";
}

std::string wick_pairs(const std::string& row, const std::string& extra = "") {
    return "kind: wick_pairs\ntitle: extreme\nsize: [13, 16]\ndpi: 30\nsweep: 2\nsamples: 60\n" +
           extra + "rows:\n  - " + row + "\n";
}

// check says ok, run exits 0 (every comparison within its tolerance) and writes the set.
void renders(const std::string& text) {
    INFO(text);
    TempDir d;
    const auto file = d.write("x.yaml", text);
    const auto checked = run({"check", file.string()});
    INFO(checked.err);
    CHECK(checked.status == 0);
    const auto ran = run({"run", file.string(), "-o", d / "out", "--format", "png", "--quiet"});
    INFO(ran.err);
    CHECK(ran.status == 0);
    CHECK(without_layout_warnings(ran.err).empty());  // an extreme may crowd its layout
    CHECK(fs::exists(d / "out/x.png"));
    CHECK(fs::exists(d / "out/x.json"));
}

// check and run both refuse with exit 2, one line at `at` (LINE:COL) holding `phrase`,
// and run writes nothing.
void refused(const std::string& text, const std::string& at, const std::string& phrase) {
    INFO(text);
    TempDir d;
    const auto file = d.write("x.yaml", text);
    const auto checked = run({"check", file.string()});
    INFO(checked.err);
    CHECK(checked.status == 2);
    const auto err = lines(checked.err);
    REQUIRE(err.size() == 1);
    CHECK(err[0].rfind(file.string() + ":" + at + ": error: ", 0) == 0);
    CHECK(err[0].find(phrase) != std::string::npos);
    const auto ran = run({"run", file.string(), "-o", d / "out"});
    CHECK(ran.status == 2);
    CHECK(lines(ran.err) == err);
    CHECK_FALSE(fs::exists(d / "out"));
}

}  // namespace

TEST_CASE("attitude bodies of any size are drawn in units of their own size",
          "[extremes][attitude][3d]") {
    for (const std::string body :
         {"{moments: [3e80, 2e80, 1.5e80], omega: [1, 0.1, 0.1]}",
          "{moments: [3e-46, 2e-46, 1.5e-46], omega: [1, 0.1, 0.1]}",
          "{moments: [3e-25, 2e-25, 1.5e-25], omega: [1, 0.1, 0.1]}",
          "{box: [1e100, 1, 2], mass: 1, omega: [1, 0.1, 0.1]}",
          "{box: [1e-30, 2e-30, 3e-30], mass: 1e-20, omega: [0.1, 1, 0.05]}"})
        renders(attitude(body));
}

TEST_CASE("a flat body is one at any scale: the triangle check is exact and relative",
          "[extremes][attitude][3d]") {
    // 3e-20 rounds up and 2e-20 + 1e-20 down: the doubles miss I1 = I2 + I3 by an ulp.
    renders(attitude("{moments: [3e-20, 2e-20, 1e-20], omega: [1, 0.1, 0.1]}"));
    renders(attitude("{moments: [3, 2, 1], omega: [1, 0.1, 0.1]}"));
    refused(attitude("{moments: [3.0000000000000009e-20, 2e-20, 1e-20], omega: [1, 0.1, 0.1]}"),
            "8:15", "each at most the sum of the other two");
}

TEST_CASE("attitude invariants beyond the doubles are refused as params refuses them",
          "[extremes][attitude]") {
    refused(attitude("{moments: [3, 2, 1], omega: [1e200, 1e199, 1e199]}"), "8:5",
            "expected body 1 to have its energy ½ Σ I ω², |L| and the invariants C1, C3 within "
            "the doubles");
}

TEST_CASE("polhodes near a steady spin and at any |ω| render", "[extremes][polhodes][3d]") {
    // T just above 2π/√C1: a small loop about axis 1.
    renders(polhodes("{T: 6.2832}"));
    // The polhode on the unit sphere does not depend on |ω|.
    renders(polhodes("{omega: [1e200, 1e198, 1e198]}"));
    renders(polhodes("{omega: [1e-200, 1e-202, 1e-202]}"));
}

TEST_CASE("the default attitude step meets the default tolerance, or the budget refuses it",
          "[extremes][attitude][3d]") {
    // Symmetric tops that the body's step alone left at 1.6e-6 and 0.03 rad.
    renders(attitude("{moments: [2, 2, 1], omega: [1, 0.1, 0.1]}"));
    renders(attitude("{moments: [1, 1, 1e-300], omega: [1, 0.1, 0.1]}"));
    renders("periods: 20\n" + attitude("{moments: [2, 2, 1], omega: [1, 0.1, 0.1]}"));
    // A near-sphere turns 4.4e6 rad per period of ω: the step that keeps its attitude
    // needs more than the budget (it was refused as "an unbound motion" with no line).
    refused(attitude("{moments: [1.000001, 1, 0.999999], omega: [1, 0.1, 0.1]}"), "7:1",
            "expected at most 1e+09 RK4 steps per experiment");
}

namespace {

// Where the value of the row's epsilon begins: line 8, after "  - ".
std::string epsilon_at(const std::string& row) {
    return "8:" + std::to_string(5 + row.find("epsilon: ") + 9);
}

}  // namespace

TEST_CASE("wick_pairs rows at the harmonic limit are refused: a spectrum of one line",
          "[extremes][wick_pairs]") {
    // Internal errors (a NaN axis) at 1e-100 and 5e-324, exit 3 with a panel off by 1e-6
    // at 1e-20 and by 1e121 at 1e-300.
    for (const std::string row :
         {"{regime: single_well, epsilon: 1e-20}", "{regime: single_well, epsilon: 1e-100}",
          "{regime: single_well, epsilon: 1e-300}", "{regime: barrier_well, epsilon: 5e-324}",
          "{regime: barrier_well, epsilon: 1e-16}"})
        refused(wick_pairs(row), epsilon_at(row), "a spectrum of one line at epsilon = ");
    renders(wick_pairs("{regime: single_well, epsilon: 1e-12}"));
    renders(wick_pairs("{regime: pure_quartic, epsilon: 1e-300}"));
    renders(wick_pairs("{regime: harmonic, epsilon: 1e-300}"));
}

TEST_CASE("wick_pairs rows 1e-13 above the well bottom render: the image lingers at its barrier",
          "[extremes][wick_pairs]") {
    // Exit 3 with RK4 off by 2.8e-9 while its state was Q itself (core/wick.cpp).
    renders(wick_pairs("{regime: double_well_inside, epsilon: -0.4999999999999}"));
}

TEST_CASE("wick_pairs rows whose image starts near the escape level are refused",
          "[extremes][wick_pairs]") {
    // The escape time missed τ* by 9e-4 at 1e20 and by 100% at 1e50 (the start above the
    // level); the harmonic archetype at 1e200 was an internal error (acosh of a level
    // below the amplitude).
    for (const std::string row :
         {"{regime: single_well, epsilon: 1e20}", "{regime: single_well, epsilon: 1e50}",
          "{regime: pure_quartic, epsilon: 1e300}", "{regime: double_well_over, epsilon: 1e20}",
          "{regime: harmonic, epsilon: 1e200}"})
        refused(wick_pairs(row), epsilon_at(row), "times below 'escape_level' (100000000)");
    renders(wick_pairs("{regime: single_well, epsilon: 1e8}"));
    // The same row with a level that leaves room.
    renders(wick_pairs("{regime: single_well, epsilon: 1e20}", "escape_level: 1e15\n"));
}
