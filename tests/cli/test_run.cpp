// SPDX-License-Identifier: BSD-3-Clause
// quartic-report run | check | new, driven through the built binary: the paper's
// figures render deterministically at the requested size with embedded fonts, and
// bad experiment files write nothing and exit 2.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "run_binary.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using quartic::cli::test::lines;
using quartic::cli::test::run;
using quartic::cli::test::without_layout_warnings;

namespace {

const std::vector<std::string> paper_figures = {
    QUARTIC_FIGURES "/fig1-archetypes.yaml",
    QUARTIC_FIGURES "/validation-oscillatory.yaml",
    QUARTIC_FIGURES "/validation-separatrix.yaml",
    QUARTIC_FIGURES "/figS1-wick.yaml",
};

using quartic::test::TempDir;

std::string slurp(const fs::path& file) { return quartic::test::read_file(file); }

std::string shell(const std::string& command) {
    std::string out;
    FILE* p = popen(command.c_str(), "r");
    REQUIRE(p != nullptr);
    char buf[4096];
    for (std::size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
    REQUIRE(pclose(p) == 0);
    return out;
}

// Width and height from the PNG's IHDR chunk (big-endian, bytes 16..23).
std::pair<unsigned, unsigned> png_size(const std::string& png) {
    REQUIRE(png.size() > 24);
    REQUIRE(png.compare(1, 3, "PNG") == 0);
    auto be32 = [&](std::size_t at) {
        unsigned v = 0;
        for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(png[at + i]);
        return v;
    };
    return {be32(16), be32(20)};
}

std::vector<std::string> run_args(const std::vector<std::string>& files, const std::string& dir) {
    std::vector<std::string> args{"run"};
    args.insert(args.end(), files.begin(), files.end());
    args.insert(args.end(), {"-o", dir, "--paper", dir + "/paper.pdf", "--quiet"});
    return args;
}

bool empty_dir(const fs::path& dir) { return !fs::exists(dir) || fs::is_empty(dir); }

}  // namespace

TEST_CASE("run: the paper's figures are byte-identical from run to run", "[run]") {
    TempDir a, b;
    const auto first = run(run_args(paper_figures, a.path().string()));
    REQUIRE(first.status == 0);
    CHECK(first.out.empty());
    // --quiet; the faults the layout check still finds in figures/ are the figure-quality
    // issue's to fix.
    CHECK(without_layout_warnings(first.err).empty());
    REQUIRE(run(run_args(paper_figures, b.path().string())).status == 0);
    std::size_t compared = 0;
    for (const auto& entry : fs::directory_iterator(a.path())) {
        INFO(entry.path().filename());
        CHECK(slurp(entry.path()) == slurp(b.path() / entry.path().filename()));
        ++compared;
    }
    CHECK(compared == 3 * paper_figures.size() + 1);  // png, pdf, json each, and paper.pdf
}

TEST_CASE("run: PNG size from size and dpi, PDF pages and embedded fonts", "[run]") {
    TempDir dir;
    REQUIRE(run(run_args(paper_figures, dir.path().string())).status == 0);
    // fig1-archetypes.yaml asks for 10 x 6 in at 150 dpi.
    CHECK(png_size(slurp(dir / "fig1-archetypes.png")) == std::pair<unsigned, unsigned>{1500, 900});
    // figS1-wick.yaml asks for 10 x 5 in at 150 dpi.
    CHECK(png_size(slurp(dir / "figS1-wick.png")) == std::pair<unsigned, unsigned>{1500, 750});
    const std::string info = shell("pdfinfo '" + dir / "paper.pdf" + "'");
    CHECK(info.find("Pages:           5") != std::string::npos);        // the table, then 4 figures
    CHECK(info.find("Sat Jan  1 00:00:00 2000") != std::string::npos);  // fixed dates
    const std::string fig_info = shell("pdfinfo '" + dir / "fig1-archetypes.pdf" + "'");
    CHECK(fig_info.find("Title:           Nine irreducible quartic archetypes") !=
          std::string::npos);
    CHECK(fig_info.find("Author:          quartic-report") != std::string::npos);
    // pdffonts: two header lines, then one line per font whose "emb" column is "yes".
    for (const char* pdf : {"paper.pdf", "validation-oscillatory.pdf"}) {
        const auto rows = lines(shell("pdffonts '" + dir / pdf + "'"));
        REQUIRE(rows.size() > 2);
        for (std::size_t i = 2; i < rows.size(); ++i) {
            INFO(pdf << ": " << rows[i]);
            CHECK(rows[i].find("DejaVu") != std::string::npos);
            CHECK(rows[i].find(" yes ") != std::string::npos);
        }
    }
}

TEST_CASE("run: --format png writes no PDF, and the JSON always", "[run]") {
    TempDir dir;
    const auto r = run({"run", paper_figures[3], "-o", dir.path().string(), "--format", "png"});
    REQUIRE(r.status == 0);
    CHECK(lines(r.err).size() == 1);  // one progress line per file
    CHECK(fs::exists(dir / "figS1-wick.png"));
    CHECK(fs::exists(dir / "figS1-wick.json"));
    CHECK_FALSE(fs::exists(dir / "figS1-wick.pdf"));
}

TEST_CASE("run and check: every broken experiment file exits 2 and writes nothing", "[run]") {
    std::vector<std::string> bad;
    for (const auto& entry : fs::directory_iterator(QUARTIC_REPORT_TESTS "/bad"))
        if (entry.path().extension() == ".yaml") bad.push_back(entry.path().string());
    bad.push_back(QUARTIC_REPORT_TESTS "/bad");                // a directory
    bad.push_back(QUARTIC_REPORT_TESTS "/no-such-file.yaml");  // a missing path
    REQUIRE(bad.size() >= 25);
    for (const std::string& file : bad) {
        INFO(file);
        TempDir dir;
        const fs::path out = dir.path() / "out";
        const auto r = run({"run", file, "-o", out.string()});
        CHECK(r.status == 2);
        CHECK(r.out.empty());
        CHECK(r.err.find(file) != std::string::npos);
        CHECK(empty_dir(out));
        const auto c = run({"check", file});
        CHECK(c.status == 2);
        CHECK(c.err.find(file) != std::string::npos);
    }
}

TEST_CASE("run: one bad file among good ones writes nothing at all", "[run]") {
    TempDir dir;
    auto files = paper_figures;
    files.push_back(QUARTIC_REPORT_TESTS "/bad/kind-typo.yaml");
    const auto r = run(run_args(files, dir.path().string()));
    CHECK(r.status == 2);
    CHECK(empty_dir(dir.path()));
}

TEST_CASE("run: bad flags exit 2 with one line naming the flag", "[run]") {
    TempDir dir;
    struct Case {
        std::vector<std::string> args;
        const char* flag;
    };
    const Case cases[] = {
        {{"run", paper_figures[0], "-o", dir.path().string(), "--format", "gif"}, "--format"},
        {{"run", paper_figures[0], "-o", dir.path().string(), "--jobs", "0"}, "--jobs"},
        {{"run", paper_figures[0], "-o", dir.path().string(), "--jobs", "two"}, "--jobs"},
        {{"run", "-o", dir.path().string()}, "files"},
        {{"new", "bogus"}, "KIND"},
        // a file where a directory must be, and a directory where the report must be
        {{"run", paper_figures[0], "-o", dir / "a-file"}, "-o"},
        {{"run", paper_figures[0], "-o", (fs::path(dir / "a-file") / "sub").string()}, "-o"},
        {{"run", paper_figures[0], "-o", dir / "out", "--paper", dir.path().string()}, "--paper"},
        {{"run", paper_figures[0], "-o", dir / "out", "--paper",
          (fs::path(dir / "a-file") / "paper.pdf").string()},
         "--paper"},
    };
    std::ofstream(dir / "a-file") << "not a directory\n";
    for (const Case& c : cases) {
        const auto r = run(c.args);
        INFO(r.err);
        CHECK(r.status == 2);
        CHECK(r.out.empty());
        CHECK(lines(r.err).size() == 1);
        CHECK(r.err.find(c.flag) != std::string::npos);
    }
    // nothing written: the folder holds only the file put there
    CHECK(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator{}) == 1);
}

namespace {

// The kinds `new` offers, from its refusal of an unknown one: "KIND: expected one of a, b, got 'x'".
std::vector<std::string> kinds_of_new() {
    const auto r = run({"new", "no-such-kind"});
    REQUIRE(r.status == 2);
    const std::string lead = "expected one of ", tail = ", got";
    const auto a = r.err.find(lead), b = r.err.find(tail);
    REQUIRE(a != std::string::npos);
    REQUIRE(b != std::string::npos);
    std::vector<std::string> kinds;
    std::stringstream list(r.err.substr(a + lead.size(), b - a - lead.size()));
    for (std::string k; std::getline(list, k, ',');)
        kinds.push_back(k.substr(k.find_first_not_of(' ')));
    return kinds;
}

// The kinds of templates/starter-KIND.yaml, sorted as `new` lists them (the registry's order
// is not the files'): compared as sets.
std::vector<std::string> starter_file_kinds() {
    std::vector<std::string> kinds;
    for (const auto& f : fs::directory_iterator(QUARTIC_TEMPLATES)) {
        const std::string name = f.path().stem().string();
        if (name.rfind("starter-", 0) == 0) kinds.push_back(name.substr(8));
    }
    const std::vector<std::string> listed = kinds_of_new();
    std::sort(kinds.begin(), kinds.end(), [&](const std::string& x, const std::string& y) {
        return std::find(listed.begin(), listed.end(), x) <
               std::find(listed.begin(), listed.end(), y);
    });
    return kinds;
}

}  // namespace

TEST_CASE("check passes the paper's figures, new prints starters that check accepts", "[run]") {
    std::vector<std::string> args{"check", "--quiet"};
    args.insert(args.end(), paper_figures.begin(), paper_figures.end());
    const auto r = run(args);
    CHECK(r.status == 0);
    CHECK(r.out.empty());
    const std::vector<std::string> kinds = kinds_of_new();
    CHECK(kinds == starter_file_kinds());
    for (const std::string& kind : kinds) {
        INFO(kind);
        TempDir dir;
        const std::string file = dir / (std::string("my-") + kind + ".yaml");
        std::ofstream(file).close();  // run() opens stdout_path without creating it
        REQUIRE(run({"new", kind}, file).status == 0);
        const auto c = run({"check", file});
        CHECK(c.status == 0);
        CHECK(c.err.find(std::string("ok (") + kind) != std::string::npos);
    }
}

TEST_CASE("run: huge, deeply nested and alias-bomb files are refused without a crash", "[run]") {
    TempDir dir;
    const std::string big = dir / "big.yaml";
    {
        std::ofstream f(big);
        f << "kind: archetypes\ntitle: '" << std::string(10 * 1024 * 1024, 'x') << "'\n";
    }
    const std::string deep = dir / "deep.yaml";
    {
        std::ofstream f(deep);
        f << "kind: " << std::string(100000, '[') << "\n";
    }
    const std::string bomb = dir / "bomb.yaml";
    {
        std::ofstream f(bomb);
        f << "a: &a [x, x, x, x, x, x, x, x, x]\n";
        for (char c = 'b'; c <= 'k'; ++c)
            f << c << ": &" << c << " [*" << char(c - 1) << ", *" << char(c - 1) << ", *"
              << char(c - 1) << ", *" << char(c - 1) << ", *" << char(c - 1) << ", *" << char(c - 1)
              << "]\n";
        f << "kind: archetypes\n";
    }
    for (const std::string& file : {big, deep, bomb}) {
        INFO(file);
        const fs::path out = dir.path() / "out";
        const auto r = run({"run", file, "-o", out.string()});
        CHECK(r.status == 2);
        CHECK(r.err.find(file) != std::string::npos);
        CHECK(empty_dir(out));
    }
}
