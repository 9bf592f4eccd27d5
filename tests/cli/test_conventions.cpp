// SPDX-License-Identifier: BSD-3-Clause
// The command line's conventions (docs/design.md §3): `-` is standard input for an
// experiment file, within the same size bound and with the same diagnostics as a file;
// --output is -o; the unknown-subcommand message lists every subcommand of --help; `new`
// without a kind lists the kinds; the man page's solve synopsis is the README's, and it
// has AUTHORS and COPYRIGHT; the README names no file outside the repository.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "run_binary.hpp"
#include "temp_dir.hpp"

using quartic::cli::test::lines;
using quartic::cli::test::run;
using quartic::test::read_file;
using quartic::test::TempDir;

namespace fs = std::filesystem;

namespace {

// The words of `text` in the lines after `header` up to the next blank line, first word
// of each ("Subcommands:" of --help).
std::vector<std::string> listed_under(const std::string& text, const std::string& header) {
    std::vector<std::string> out;
    bool on = false;
    for (const auto& line : lines(text)) {
        if (line == header) {
            on = true;
        } else if (on && line.empty()) {
            break;
        } else if (on) {
            std::istringstream words(line);
            std::string first;
            words >> first;
            out.push_back(first);
        }
    }
    return out;
}

std::vector<std::string> kinds() {
    const auto help = run({"new", "--help"}).out;
    std::smatch m;
    REQUIRE(std::regex_search(help, m, std::regex("Kinds: ([^.]+)\\.")));
    std::vector<std::string> out;
    const std::regex word("[a-z_0-9]+");
    const std::string list = m[1];
    for (std::sregex_iterator it(list.begin(), list.end(), word), end; it != end; ++it)
        out.push_back(it->str());
    return out;
}

std::string source(const std::string& name) {
    return read_file(fs::path(QUARTIC_SOURCE_DIR) / name);
}

std::string squeezed(const std::string& text) {
    return std::regex_replace(text, std::regex("\\s+"), " ");
}

// The man page source's synopsis of `sub` as text: .B/.I words with spaces, .BR/.IR/.RB
// pieces joined, groff's \- and \& undone.
std::string man_synopsis(const std::string& page, const std::string& sub) {
    const std::string start = ".SY quartic-report\n.B " + sub + "\n";
    const auto from = page.find(start);
    REQUIRE(from != std::string::npos);
    const auto to = page.find(".YS", from);
    std::string out = "quartic-report " + sub;
    for (const auto& line : lines(page.substr(from + start.size(), to - from - start.size()))) {
        std::istringstream words(line);
        std::string macro, word;
        words >> macro;
        std::string joined;
        const bool alternate = macro.size() == 3;  // .BR, .IR, .RB
        if (macro[0] != '.') joined = macro;
        while (words >> word) joined += (alternate || joined.empty() ? "" : " ") + word;
        out += " " + joined;
    }
    out = std::regex_replace(out, std::regex("\\\\-"), "-");
    out = std::regex_replace(out, std::regex("\\\\&"), "");
    return squeezed(out);
}

// The README's synopsis line of `sub` and its continuation lines, in the ``` block.
std::string readme_synopsis(const std::string& readme, const std::string& sub) {
    std::string out;
    bool on = false;
    for (const auto& line : lines(readme)) {
        if (line.starts_with("quartic-report " + sub + " "))
            on = true;
        else if (on && !line.starts_with(" "))
            break;
        if (on) out += line + " ";
    }
    REQUIRE_FALSE(out.empty());
    return squeezed(out.substr(0, out.size() - 1));
}

}  // namespace

TEST_CASE("stdin: run - and check - read the experiment from standard input", "[cli][stdin]") {
    TempDir dir;
    const auto starter = run({"new", "wick"}, dir / "wick.yaml");
    REQUIRE(starter.status == 0);
    const auto checked = run({"check", "-"}, "", dir / "wick.yaml");
    CHECK(checked.status == 0);
    CHECK(checked.err == "<stdin>: ok (wick)\n");

    const auto ran =
        run({"run", "-", "-o", dir / "out", "--format", "png", "--quiet"}, "", dir / "wick.yaml");
    CHECK(ran.status == 0);
    CHECK(ran.err.empty());
    CHECK(fs::is_regular_file(dir.path() / "out" / "stdin.png"));
    CHECK(fs::is_regular_file(dir.path() / "out" / "stdin.json"));
    // The same figure as from the file, but for the file name in its provenance.
    const auto from_file =
        run({"run", dir / "wick.yaml", "-o", dir / "file", "--format", "png", "--quiet"});
    CHECK(from_file.status == 0);
    CHECK(read_file(dir.path() / "out" / "stdin.json").find("\"<stdin>\"") != std::string::npos);
}

TEST_CASE("stdin: bad input on standard input is named <stdin>:LINE:COL, exit 2, nothing written",
          "[cli][stdin]") {
    TempDir dir;
    const auto bad = dir.write("bad.yaml", "kind: wick\ntitle: [1, 2\n");
    const auto r = run({"run", "-", "-o", dir / "out"}, "", bad.string());
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(std::regex_search(r.err, std::regex("^<stdin>:[0-9]+:[0-9]+: error: expected")));
    CHECK_FALSE(fs::exists(dir.path() / "out"));

    const auto c = run({"check", "-"}, "", bad.string());
    CHECK(c.status == 2);
    CHECK(c.err == r.err);
}

TEST_CASE("stdin: more than 1 MiB on standard input is refused, as a file is", "[cli][stdin]") {
    TempDir dir;
    // A valid experiment followed by a comment that takes it past the bound.
    const auto big = dir.write("big.yaml", "kind: wick\n#" + std::string(1 << 20, 'x') + "\n");
    const auto r = run({"run", "-", "-o", dir / "out"}, "", big.string());
    CHECK(r.status == 2);
    CHECK(r.err ==
          "<stdin>: error: expected at most 1048576 bytes (experiment files are at most 1 MiB), "
          "got more\n");
    CHECK_FALSE(fs::exists(dir.path() / "out"));
    CHECK(run({"check", "-"}, "", big.string()).err == r.err);
}

TEST_CASE("stdin: '-' twice is refused before anything is read", "[cli][stdin]") {
    TempDir dir;
    for (const char* command : {"run", "check"}) {
        const auto r = run({command, "-", "-"});
        CHECK(r.status == 2);
        CHECK(r.err == std::string("quartic-report ") + command +
                           ": FILE: expected '-' (standard input) at most once, got it 2 times\n");
    }
}

TEST_CASE("output: --output is the long form of -o", "[cli]") {
    TempDir dir;
    REQUIRE(run({"new", "wick"}, dir / "w.yaml").status == 0);
    const auto r =
        run({"run", dir / "w.yaml", "--output", dir / "out", "--format", "png", "--quiet"});
    CHECK(r.status == 0);
    CHECK(fs::is_regular_file(dir.path() / "out" / "w.png"));
    // Named as -o is, by its first name.
    const auto empty = run({"run", dir / "w.yaml", "--output", ""});
    CHECK(empty.status == 2);
    CHECK(empty.err == "quartic-report run: -o: expected a directory name, got ''\n");
    const auto missing = run({"run", dir / "w.yaml", "--output", "--quiet"});
    CHECK(missing.status == 2);
    CHECK(missing.err == "quartic-report: --output: expected a value, got the flag '--quiet'\n");
}

TEST_CASE("subcommands: an unknown one is answered with every subcommand of --help", "[cli]") {
    const auto subs = listed_under(run({"--help"}).out, "Subcommands:");
    REQUIRE(subs.size() >= 7);
    std::string expected;
    for (std::size_t i = 0; i < subs.size(); ++i)
        expected += (i == 0 ? "" : i + 1 == subs.size() ? " or " : ", ") + subs[i];
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"render"}, std::vector<std::string>{}}) {
        const auto r = run(args);
        CHECK(r.status == 2);
        CHECK(r.out.empty());
        CHECK(r.err.find(": expected " + expected + " (see --help)\n") != std::string::npos);
    }
}

TEST_CASE("new: without a kind, the message lists every kind", "[cli]") {
    const auto all = kinds();
    REQUIRE(all.size() >= 11);
    const auto r = run({"new"});
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    std::string list;
    for (const auto& k : all) list += (list.empty() ? "" : ", ") + k;
    CHECK(r.err == "quartic-report new: KIND: expected one of " + list + ", got nothing\n");
}

TEST_CASE("man page: the solve synopsis is the README's, with AUTHORS and COPYRIGHT",
          "[cli][man]") {
    const std::string page = source("man/quartic-report.1.in");
    const std::string readme = source("README.md");
    CHECK(man_synopsis(page, "solve") == readme_synopsis(readme, "solve"));
    CHECK(man_synopsis(page, "run") == readme_synopsis(readme, "run"));
    for (const char* section : {"\n.SH AUTHORS\n", "\n.SH COPYRIGHT\n"})
        CHECK(page.find(section) != std::string::npos);
}

TEST_CASE("README: every file it names is in the repository", "[cli][docs]") {
    // Paths are written in backticks; none leaves the tree.
    const std::string readme = source("README.md");
    const std::regex outside("`\\.\\./[^`]*`");
    std::smatch m;
    CHECK_FALSE(std::regex_search(readme, m, outside));
    INFO(m.str());
}
