// SPDX-License-Identifier: BSD-3-Clause
// The names of the validation metrics (report/metric.hpp) of every figure under figures/,
// as the report's table shows them: in the paper's words, no code name. A `_` the rich
// text does not set as a subscript (plot::script_runs: "single_well", "L_drift") is a
// YAML key or a member's name printed as it is.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "figures/figure_checks.hpp"
#include "plot/markup.hpp"
#include "report/rich_text.hpp"

namespace fs = std::filesystem;
using namespace quartic;

namespace {

// The text of `name` left as written (no script), where a bare `_` shows.
std::string unscripted(const std::string& name) {
    std::string out;
    for (const plot::ScriptRun& r : plot::script_runs(name))
        if (r.script == plot::Script::none) out += r.text;
    return out;
}

}  // namespace

TEST_CASE("metric names: a bare `_` is found, a subscript is not", "[report][metric]") {
    CHECK(unscripted("single_well (+1, +1), ε = 0.5").find('_') != std::string::npos);
    CHECK(unscripted("row 1: energy_balance, |E − E(0)|").find('_') != std::string::npos);
    CHECK(unscripted("Ω_L τ* (RK4 escape) − κ").find('_') == std::string::npos);
    CHECK(unscripted("angle of R_exactᵀ R_rk4").find('_') == std::string::npos);
}

TEST_CASE("metric names: no figure under figures/ names a metric by a code name",
          "[report][metric]") {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(fs::path(QUARTIC_TEMPLATES) / ".." / "figures"))
        if (entry.path().extension() == ".yaml") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    REQUIRE(files.size() >= 13);
    std::size_t named = 0;
    for (const fs::path& file : files) {
        INFO(file.filename().string());
        const auto built = report::test::build(report::load_experiment(file));
        for (const report::Metric& m : built.b.metrics) {
            INFO(m.name);
            CHECK(unscripted(m.name).find('_') == std::string::npos);
            ++named;
        }
    }
    CHECK(named >= 40);
}

TEST_CASE("captions and titles: no figure under figures/ shows a bare `_`",
          "[report][metric][rich_text]") {
    // What the report PDF and the HTML page set from them (report/rich_text.hpp: equation
    // labels named, then scripts): a `_` after a letter inside a word ("2EI_mid",
    // "2Ω_L") is not a subscript there.
    std::size_t texts = 0;
    for (const auto& entry :
         fs::directory_iterator(fs::path(QUARTIC_TEMPLATES) / ".." / "figures")) {
        if (entry.path().extension() != ".yaml") continue;
        const report::Experiment e = report::load_experiment(entry.path());
        for (const std::string& text : {e.figure.title, e.figure.caption}) {
            INFO(entry.path().filename().string() << ": " << text);
            CHECK(unscripted(report::named_equations(text)).find('_') == std::string::npos);
            ++texts;
        }
    }
    CHECK(texts >= 26);
}
