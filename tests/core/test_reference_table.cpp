// SPDX-License-Identifier: BSD-3-Clause
// The reference tables' loader (reference_table.hpp): each table in tests/data holds the
// row count stated for it, and a table that lost rows is refused, so that a regenerated
// table cut short cannot pass the tests that read it.
#include <catch2/catch.hpp>

#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "reference_table.hpp"
#include "temp_dir.hpp"

using quartic::test::ReferenceTable;

namespace {

// The lines of a committed table.
std::vector<std::string> lines_of(const std::string& relative_path) {
    std::ifstream in(std::string(QUARTIC_TEST_DATA) + "/" + relative_path);
    std::vector<std::string> out;
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

std::string joined(const std::vector<std::string>& lines, std::size_t count) {
    std::string out;
    for (std::size_t i = 0; i < count; ++i) out += lines[i] + "\n";
    return out;
}

}  // namespace

TEST_CASE("every reference table holds the rows stated for it", "[reference_table]") {
    for (const char* name : {"core/elliptic.csv", "core/motion_state.csv", "wick/wick_images.csv",
                             "wick/wick_barrier.csv", "rigid_body/euler_mpmath.csv"}) {
        INFO(name);
        const ReferenceTable t(name);
        CHECK(t.size() == quartic::test::expected_rows(name));
    }
    CHECK_THROWS_AS(quartic::test::expected_rows("core/unknown.csv"), std::runtime_error);
}

TEST_CASE("a table cut short, or a header alone, is refused", "[reference_table]") {
    const quartic::test::TempDir dir;
    const std::string name = "core/elliptic.csv";
    const std::vector<std::string> lines = lines_of(name);
    const std::size_t rows = quartic::test::expected_rows(name);
    REQUIRE(lines.size() > rows);
    // The whole table copied loads; without its last row, or with its comments and
    // header only, it does not.
    const auto whole = dir.write("whole.csv", joined(lines, lines.size()));
    CHECK(ReferenceTable(whole.string(), rows).size() == rows);
    const auto shorter = dir.write("shorter.csv", joined(lines, lines.size() - 1));
    CHECK_THROWS_WITH(
        ReferenceTable(shorter.string(), rows),
        Catch::Contains(std::to_string(rows - 1) + " rows; expected " + std::to_string(rows)));
    const auto header = dir.write("header.csv", joined(lines, lines.size() - rows));
    CHECK_THROWS_WITH(ReferenceTable(header.string(), rows), Catch::Contains("0 rows"));
    // A row cut in the middle of a line.
    std::string cut = joined(lines, lines.size() - 1);
    cut += lines.back().substr(0, lines.back().rfind(',')) + "\n";
    const auto partial = dir.write("partial.csv", cut);
    CHECK_THROWS_WITH(ReferenceTable(partial.string(), rows), Catch::Contains("cells under"));
}
