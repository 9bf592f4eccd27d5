// SPDX-License-Identifier: BSD-3-Clause
// quartic-report run --html: the page is refused where --paper would be (a directory,
// an input, another output of the run), and written beside the figures otherwise, also
// when a comparison fails.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "run_binary.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using quartic::cli::test::run;
using quartic::test::TempDir;

TEST_CASE("run --html: a directory, an input or another output is refused, nothing written",
          "[run][html]") {
    TempDir in;
    const std::string yaml = in / "fig.yaml";
    std::ofstream(yaml) << "kind: archetypes\n";
    struct Case {
        std::string html, phrase;
    };
    TempDir dirs;
    const Case cases[] = {
        {"", "expected an HTML file name, got ''"},
        {dirs.path().string(), "expected an HTML file name, got the directory"},
        {dirs.path().string() + "/", "expected an HTML file name, got the directory"},
        {yaml, "would overwrite the input"},
        {"OUT/fig.png", "written by the same run"},
        {"OUT/paper.pdf", "written by the same run"},
    };
    for (const Case& c : cases) {
        TempDir out;
        std::string html = c.html;
        if (html.starts_with("OUT/")) html = out / html.substr(4);
        const auto r = run(
            {"run", yaml, "-o", out.path().string(), "--paper", out / "paper.pdf", "--html", html});
        INFO(html << ": " << r.err);
        CHECK(r.status == 2);
        CHECK(r.err.find("--html") != std::string::npos);
        CHECK(r.err.find(c.phrase) != std::string::npos);
        CHECK(fs::is_empty(out.path()));
    }
}

TEST_CASE("run --html: the page beside the figures, also when a comparison fails (exit 3)",
          "[run][html]") {
    TempDir in, out;
    const std::string yaml = in / "strict.yaml";
    std::ofstream(yaml) << "kind: validation\ntolerance: 1e-30\ncases:\n"
                           "  - {sigma: 1, gamma: 1, epsilon: 0.5}\n";
    const auto r = run({"run", yaml, "-o", out / "figs", "--html", out / "index.html"});
    INFO(r.err);
    CHECK(r.status == 3);
    REQUIRE(fs::exists(out / "index.html"));
    const std::string page = quartic::test::read_file(out / "index.html");
    CHECK(page.find("src=\"./figs/strict.png\"") != std::string::npos);
    CHECK(page.find("✗ FAILED") != std::string::npos);
    CHECK(r.err.find("wrote ") != std::string::npos);
}

TEST_CASE(
    "run --html: each experiment copied beside its figure and linked there, the same "
    "bytes every run, and one read from there linked as it is",
    "[run][html]") {
    TempDir in, out;
    const std::string yaml = in / "arch.yaml";
    const std::string text = "# an experiment\nkind: archetypes\nsize: [4, 3]\ndpi: 40\n";
    std::ofstream(yaml) << text;
    const std::string page = out / "site/index.html";
    const std::vector<std::string> args{"run", yaml, "-o", out / "figs", "--html", page, "--quiet"};
    auto r = run(args);
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK(quartic::test::read_file(out / "figs/arch.yaml") == text);
    const std::string html = quartic::test::read_file(page);
    CHECK(html.find("<a href=\"./../figs/arch.yaml\">experiment (arch.yaml)</a>") !=
          std::string::npos);
    CHECK(html.find(in.path().filename().string()) == std::string::npos);  // nothing outside
    r = run(args);
    REQUIRE(r.status == 0);
    CHECK(quartic::test::read_file(page) == html);
    CHECK(quartic::test::read_file(out / "figs/arch.yaml") == text);
    // Without --html, no copy.
    TempDir plain;
    REQUIRE(run({"run", yaml, "-o", plain.path().string(), "--quiet"}).status == 0);
    CHECK(!fs::exists(plain / "arch.yaml"));

    // The experiment read from the figures' directory is its own copy: not refused as an
    // output over an input, left as it is and linked.
    const std::string inside = out / "figs/inside.yaml";
    std::ofstream(inside) << text;
    r = run({"run", inside, "-o", out / "figs", "--html", out / "figs/index.html", "--quiet"});
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK(quartic::test::read_file(inside) == text);
    CHECK(quartic::test::read_file(out / "figs/index.html")
              .find("<a href=\"./inside.yaml\">experiment (inside.yaml)</a>") != std::string::npos);

    // Standard input's copy is stdin.yaml, linked as any other.
    TempDir piped;
    r = run({"run", "-", "-o", piped.path().string(), "--html", piped / "index.html", "--quiet"},
            "", yaml);
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK(quartic::test::read_file(piped / "stdin.yaml") == text);
    CHECK(quartic::test::read_file(piped / "index.html")
              .find("<a href=\"./stdin.yaml\">experiment (stdin.yaml)</a>") != std::string::npos);
}
