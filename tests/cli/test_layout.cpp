// SPDX-License-Identifier: BSD-3-Clause
// The layout check from the command (docs/design.md §3, "The layout check"): check and run
// name each fault on stderr, `FILE: panel P: ...`; the figure is still written; check
// --strict fails on one; `layout_accept` silences the one it names, and is read like any
// other key.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "run_binary.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using quartic::cli::test::lines;
using quartic::cli::test::run;
using quartic::test::TempDir;

namespace {

// The archetypes with no room above the (−1, +1) barrier tops: that panel's "separatrix
// ε = ½" goes below them, onto its dashed line of energies.
const std::string archetypes = "kind: archetypes\nv_range: [-1, 0.6]\n";
const std::string accept =
    "layout_accept:\n"
    "  - {rule: on_data, text: \"separatrix ε = ½\", reason: \"the label names its line\"}\n";

}  // namespace

TEST_CASE("check and run name a layout fault, and the figure is still written", "[layout]") {
    TempDir d;
    const auto file = d.write("arch.yaml", archetypes);
    const std::string fault = file.string() + ": panel 4: 'separatrix ε = ½' crosses the data";

    const auto checked = run({"check", "--quiet", file.string()});
    CHECK(checked.status == 0);
    CHECK(lines(checked.err) == std::vector<std::string>{fault});

    const auto strict = run({"check", "--strict", "--quiet", file.string()});
    CHECK(strict.status == 2);
    CHECK(lines(strict.err) == std::vector<std::string>{fault});

    const auto ran = run({"run", "--quiet", file.string(), "-o", d / "out"});
    CHECK(ran.status == 0);
    CHECK(lines(ran.err) == std::vector<std::string>{fault});
    CHECK(fs::exists(fs::path(d / "out") / "arch.png"));
}

TEST_CASE("layout_accept silences the fault it names, with its reason", "[layout]") {
    TempDir d;
    const auto file = d.write("arch.yaml", archetypes + accept);
    const auto strict = run({"check", "--strict", "--quiet", file.string()});
    CHECK(strict.status == 0);
    CHECK(strict.err.empty());
}

TEST_CASE("layout_accept is refused where its entries are wrong, at their place", "[layout]") {
    TempDir d;
    const auto file = d.write("arch.yaml", archetypes +
                                               "layout_accept:\n"
                                               "  - {rule: nearby, text: a, reason: b}\n"
                                               "  - {rule: overlap, text: a}\n"
                                               "  - 3\n");
    const auto checked = run({"check", file.string()});
    CHECK(checked.status == 2);
    const auto err = lines(checked.err);
    REQUIRE(err.size() == 3);
    CHECK(err[0].rfind(file.string() + ":4:12: error: expected 'rule' of accepted fault 1 to be "
                                       "one of overlap, on_data, off_canvas, sparse",
                       0) == 0);
    CHECK(err[1].rfind(file.string() + ":5:5: error: expected key 'reason'", 0) == 0);
    CHECK(err[2].rfind(file.string() + ":6:5: error: expected accepted fault 3 to be a mapping",
                       0) == 0);
}

// The gate .ci/run applies (docs/design.md §3, "The layout check"): the committed figures
// have no layout fault, so that `make test` fails as CI does when one comes back.
TEST_CASE("every experiment of figures/ passes check --strict", "[layout][3d]") {
    std::vector<std::string> args{"check", "--strict", "--quiet"};
    for (const auto& entry : fs::directory_iterator(QUARTIC_FIGURES))
        if (entry.path().extension() == ".yaml") args.push_back(entry.path().string());
    std::sort(args.begin() + 3, args.end());
    REQUIRE(args.size() >= 13);
    const auto checked = run(args);
    CHECK(lines(checked.err) == std::vector<std::string>{});
    CHECK(checked.status == 0);
}
