// SPDX-License-Identifier: BSD-3-Clause
// One version (the CMake project's, QUARTIC_PROJECT_VERSION): `--version`, the latest
// release of CHANGELOG.md, CITATION.cff's `version` and the first entry of the Debian
// changelog (packaging/debian/changelog, as VERSION-RELEASE) all say it.
#include <catch2/catch.hpp>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "run_binary.hpp"

namespace {

std::string source_file(const std::string& name) {
    std::ifstream in(std::string(QUARTIC_SOURCE_DIR) + "/" + name);
    REQUIRE(in);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// The first capture of the first line of `text` that `pattern` matches whole.
std::string first(const std::string& text, const std::string& pattern) {
    const std::regex re(pattern);
    std::istringstream lines(text);
    std::smatch m;
    for (std::string line; std::getline(lines, line);)
        if (std::regex_match(line, m, re)) return m[1];
    FAIL("no line matches " << pattern);
    return {};
}

}  // namespace

TEST_CASE("version: --version, CHANGELOG.md, CITATION.cff and the Debian changelog agree",
          "[cli][version]") {
    const std::string version = QUARTIC_PROJECT_VERSION;
    const auto r = quartic::cli::test::run({"--version"});
    CHECK(r.status == 0);
    CHECK(r.out == "quartic-report " + version + "\n");

    const std::string changelog = source_file("CHANGELOG.md");
    // Keep a Changelog: "## [Unreleased]" first, then "## [X.Y.Z] - YYYY-MM-DD".
    CHECK(first(changelog, R"(## \[([^\]]+)\].*)") == "Unreleased");
    const std::string released = first(changelog, R"(## \[(\d+\.\d+\.\d+)\] - \d{4}-\d\d-\d\d)");
    CHECK(released == version);

    const std::string citation = source_file("CITATION.cff");
    CHECK(first(citation, R"(version: (.+))") == version);
    CHECK(first(citation, R"(date-released: (.+))") ==
          first(changelog, R"(## \[)" + released + R"(\] - (.+))"));

    const std::string debian = source_file("packaging/debian/changelog.in");
    CHECK(first(debian, R"(quartic-report \((\d+\.\d+\.\d+)-\d+\) .*)") == version);
}
