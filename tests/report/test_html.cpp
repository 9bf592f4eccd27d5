// SPDX-License-Identifier: BSD-3-Clause
// The HTML page of a run (report/html.hpp), before any browser: text escaped, failures
// first and said in words, links relative to the page, the same bytes twice, nothing
// fetched from the network, and HTML that Debian's tidy accepts. The browser checks are
// tests/report/browser/test_page.py.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "command.hpp"
#include "figures/figure_checks.hpp"
#include "report/html.hpp"
#include "report/sha256.hpp"

using namespace quartic::report;
using quartic::report::test::TempDir;

namespace {

// The figure of an experiment written to dir as NAME.yaml.
Rendered figure_of(const TempDir& dir, const std::string& name, const std::string& yaml) {
    return build_experiment(quartic::report::test::experiment_from_text(dir, name, yaml));
}

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

}  // namespace

TEST_CASE("sha256_hex: the FIPS 180-2 examples", "[report][html]") {
    CHECK(sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    CHECK(sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST_CASE("html: the page of two figures, a failure first, text as typed, relative links",
          "[report][html]") {
    TempDir dir;
    // A passing figure and a failing one (tolerance 1e-30), in that order.
    const Rendered arch = figure_of(
        dir, "arch", "kind: archetypes\ntitle: \"Tom & Jerry's <b>bold</b> \\\"quote\\\"\"\n");
    const Rendered strict = figure_of(
        dir, "strict",
        "kind: validation\ncaption: x < y\ntolerance: 1e-30\ncases:\n"
        "  - {sigma: 1, gamma: 1, epsilon: 0.5}\n  - {sigma: 1, gamma: -1, epsilon: -0.25}\n");
    REQUIRE(strict.built.metrics.size() == 2);
    REQUIRE(!strict.built.metrics[0].passed());
    const std::vector<PageFigure> figures{
        {&arch, {"arch.png", "arch.pdf", "arch.json"}, arch.experiment.sha256},
        {&strict, {"strict.png", "strict.json"}, strict.experiment.sha256}};
    const PageSettings settings{"9.9.9", dir / "out"};
    const std::string page = report_html(figures, dir.path() / "site" / "index.html", settings);

    // Escaped exactly once; never the raw markup.
    CHECK(page.find("Tom &amp; Jerry&apos;s &lt;b&gt;bold&lt;/b&gt; &quot;quote&quot;") !=
          std::string::npos);
    CHECK(page.find("<b>bold</b>") == std::string::npos);
    CHECK(page.find("x &lt; y") != std::string::npos);
    // The failures come first and are said in words, not only in colour.
    const auto first_row = page.find("<tbody>");
    REQUIRE(first_row != std::string::npos);
    CHECK(page.compare(first_row + 8, 18, "<tr class=\"failed\"") == 0);
    CHECK(count(page, "✗ FAILED") == 2);
    CHECK(page.find("0 of 2 comparisons within tolerance") != std::string::npos);
    // Links relative to the page's directory; only the files that were written.
    CHECK(page.find("src=\"./../out/arch.png\"") != std::string::npos);
    CHECK(page.find("<div class=\"image\"><a href=\"./../out/arch.png\"><img "
                    "src=\"./../out/arch.png\"") != std::string::npos);  // 10 x 6: no strip
    CHECK(page.find("href=\"./../out/arch.pdf\"") != std::string::npos);
    CHECK(page.find("href=\"./../out/strict.pdf\"") == std::string::npos);
    CHECK(page.find("href=\"./../arch.yaml\"") != std::string::npos);
    CHECK(page.find("width=\"1500\" height=\"900\"") != std::string::npos);  // 10 x 6 in at 150
    // The foot: the version and each experiment's SHA-256.
    CHECK(page.find("quartic-report 9.9.9") != std::string::npos);
    CHECK(page.find(sha256_hex(quartic::test::read_file(arch.experiment.file))) !=
          std::string::npos);
    // Self-contained: nothing from the network, no script.
    CHECK(page.find("http://") == std::string::npos);
    CHECK(page.find("https://") == std::string::npos);
    CHECK(page.find("<script") == std::string::npos);
    // The same bytes twice.
    CHECK(report_html(figures, dir.path() / "site" / "index.html", settings) == page);

    if (std::system("tidy -v > /dev/null 2>&1") != 0) {
        WARN("tidy (Debian tidy) is not installed: the validity check is skipped");
        return;
    }
    const auto file = dir / "page.html";
    std::ofstream(file) << page;
    const auto r = quartic::test::run_command("tidy -errors -q '" + file + "'");
    INFO(r.output);
    CHECK(r.exit_code == 0);  // 1: warnings, 2: errors
}

TEST_CASE(
    "html: names with ':', ' ', '_', '#', '?', '%' give encoded links to their own files "
    "and distinct ids",
    "[report][html]") {
    namespace fs = std::filesystem;
    TempDir dir;
    const std::vector<std::string> names{
        "javascript:alert(1)+.5", "a b", "a_b", "a#b", "a?b", "a%b", "a%20b", "é"};
    std::vector<Rendered> rendered;
    rendered.reserve(names.size());
    for (const std::string& name : names)
        rendered.push_back(figure_of(dir, name,
                                     "kind: validation\nperiods: 1\nsamples: 50\ncases:\n"
                                     "  - {sigma: 1, gamma: 1, epsilon: 0.5}\n"));
    const fs::path out = dir.path() / "out", site = dir.path() / "site";
    fs::create_directories(out);
    fs::create_directories(site);
    std::vector<PageFigure> figures;
    for (const Rendered& r : rendered) {
        PageFigure f{&r, {}, r.experiment.sha256};
        for (const char* ext : {".png", ".pdf", ".json"}) {
            f.files.push_back(r.experiment.name + ext);
            std::ofstream(out / f.files.back()) << "x";
        }
        figures.push_back(f);
    }
    const std::string page = report_html(figures, site / "index.html", {"9.9.9", out});
    std::ofstream(site / "index.html") << page;
    CHECK(page.find("href=\"javascript:") == std::string::npos);  // in text and alt only
    CHECK(page.find("src=\"javascript:") == std::string::npos);
    CHECK(page.find("id=\"figure-a_20b\"") != std::string::npos);
    CHECK(page.find("href=\"./../javascript%3Aalert%281%29%2B.5.yaml\"") != std::string::npos);
    CHECK(page.find("id=\"figure-a_5Fb\"") != std::string::npos);

    // Resolved as a browser does, by Python's urllib against the page's file:// address.
    if (std::system("python3 -c 'import html.parser, urllib.parse' > /dev/null 2>&1") != 0) {
        WARN("python3 is not installed: the links are not resolved");
        return;
    }
    const auto r = quartic::test::run_command("python3 '" QUARTIC_REPORT_TESTS "/html_links.py' '" +
                                              (site / "index.html").string() + "'");
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    std::vector<std::string> files, fragments, other;
    std::istringstream lines(r.output);
    for (std::string line; std::getline(lines, line);) {
        const auto space = line.find(' ');
        const std::string what = line.substr(0, space), value = line.substr(space + 1);
        (what == "file" ? files : what == "id" ? fragments : other).push_back(value);
    }
    CHECK(other.empty());  // no other scheme, no duplicate or missing id
    for (const std::string& name : names) {
        INFO(name);
        // The PNG as the image, its link to full size and the PNG link; the others once.
        for (const char* ext : {".png", ".pdf", ".json"})
            CHECK(std::count(files.begin(), files.end(),
                             fs::weakly_canonical(out / (name + ext)).string()) ==
                  (ext == std::string(".png") ? 3 : 1));
        CHECK(std::count(files.begin(), files.end(),
                         fs::weakly_canonical(dir.path() / (name + ".yaml")).string()) == 1);
    }
    std::sort(fragments.begin(), fragments.end());
    CHECK(std::unique(fragments.begin(), fragments.end()) - fragments.begin() ==
          std::ptrdiff_t(names.size()));
}

namespace {

// The text of `page` between `from` and the next `to` after it ("" when absent).
std::string between(const std::string& page, const std::string& from, const std::string& to) {
    const auto a = page.find(from);
    if (a == std::string::npos) return {};
    const auto b = page.find(to, a + from.size());
    return page.substr(a + from.size(),
                       b == std::string::npos ? std::string::npos : b - a - from.size());
}

}  // namespace

TEST_CASE(
    "html: captions, titles and cases render their scripts as <sub> and <sup>, escaped, "
    "the paper's equations by number",
    "[report][html]") {
    TempDir dir;
    const Rendered arch = figure_of(
        dir, "arch",
        "kind: archetypes\ntitle: \"Clock Ω_0 & <b>\"\ncaption: \"τ* = κ/Ω_L, e^{Ω0 τ}/2, |c_n| "
        "at ω_s/Ω0, x_{<i>} from eq. (spectral_sep) and eq:quartic_backbone; "
        "single_well and eq. (no_such) as written\"\n");
    Rendered strict = figure_of(
        dir, "strict", "kind: validation\ncases:\n  - {sigma: 1, gamma: 1, epsilon: 0.5}\n");
    REQUIRE(strict.built.metrics.size() == 1);
    strict.built.metrics[0].name = "angle of R_exactᵀ R_rk4 & Ω_L τ*";
    const std::vector<PageFigure> figures{{&arch, {"arch.png"}, arch.experiment.sha256},
                                          {&strict, {"strict.png"}, strict.experiment.sha256}};
    const std::string page = report_html(figures, dir / "index.html", {"9.9.9", dir.path()});

    CHECK(between(page, "<figcaption>", "</figcaption>") ==
          "τ* = κ/Ω<sub>L</sub>, e<sup>Ω0 τ</sup>/2, |c<sub>n</sub>| at ω<sub>s</sub>/Ω0, "
          "x<sub>&lt;i&gt;</sub> from Eq. (7) and Eq. (3); single_well and eq. (no_such) as "
          "written");
    CHECK(between(page, "<h3>", "</h3>") == "Clock Ω<sub>0</sub> &amp; &lt;b&gt;");
    CHECK(between(page, "<td class=\"case\">", "</td>") ==
          "angle of R<sub>exact</sub>ᵀ R<sub>rk4</sub> &amp; Ω<sub>L</sub> τ*");
    // Attributes keep the text, escaped, with the equations named.
    CHECK(page.find("alt=\"Clock Ω_0 &amp; &lt;b&gt;. τ* = κ/Ω_L, e^{Ω0 τ}/2") !=
          std::string::npos);
    CHECK(page.find("from Eq. (7) and Eq. (3); single_well") != std::string::npos);
    CHECK(page.find("<i>") == std::string::npos);
    CHECK(page.find("<b>") == std::string::npos);
}

TEST_CASE(
    "html: the comparisons within tolerance folded under their summary, the failures "
    "open above them",
    "[report][html]") {
    TempDir dir;
    const auto validation = [&](const std::string& name, const std::string& tolerance) {
        return figure_of(dir, name,
                         "kind: validation\ntolerance: " + tolerance +
                             "\ncases:\n  - {sigma: 1, gamma: 1, epsilon: 0.5}\n"
                             "  - {sigma: 1, gamma: -1, epsilon: -0.25}\n");
    };
    const Rendered good = validation("good", "1e-6"), bad = validation("bad", "1e-30");
    REQUIRE(good.built.metrics[0].passed());
    REQUIRE(!bad.built.metrics[0].passed());
    const PageFigure g{&good, {}, good.experiment.sha256}, b{&bad, {}, bad.experiment.sha256};

    const std::string passing = report_html({g}, dir / "index.html", {"9.9.9", dir.path()});
    CHECK(passing.find("<details>\n<summary>2 of 2 comparisons within tolerance.</summary>") !=
          std::string::npos);
    CHECK(passing.find("class=\"failed\"") == std::string::npos);

    const std::string failing = report_html({g, b}, dir / "index.html", {"9.9.9", dir.path()});
    const auto details = failing.find("<details>");
    REQUIRE(details != std::string::npos);
    CHECK(failing.find("2 of 4 comparisons within tolerance; <strong>2 failed</strong>") <
          failing.find("<table>"));
    CHECK(count(failing.substr(0, details), "<tr class=\"failed\">") == 2);
    CHECK(count(failing.substr(details), "class=\"failed\"") == 0);
    CHECK(failing.find("<summary>The 2 comparisons within tolerance</summary>") == details + 10);
    CHECK(count(failing.substr(details), "✓ pass") == 2);
    CHECK(failing.find("<details open") == std::string::npos);
}

TEST_CASE(
    "html: the PNG links to itself, a strip scrolls, the video has its poster and never "
    "the GIF, the experiment's copy is linked",
    "[report][html]") {
    TempDir dir;
    const Rendered strip = figure_of(dir, "strip", "kind: archetypes\nsize: [10, 3]\n");
    const Rendered clip =
        figure_of(dir, "clip",
                  "kind: attitude\nbodies:\n  - {moments: [3, 2, 1], omega: [1, 0.5, -0.7]}\n"
                  "frames: 3\nanimation: [mp4, gif]\nanimation_frames: 4\nanimation_width: 320\n"
                  "animation_height: 180\n");
    const std::vector<PageFigure> figures{
        {&strip, {"strip.png", "strip.json"}, strip.experiment.sha256},
        {&clip,
         {"clip.png", "clip.json", "clip.gif", "clip.mp4", "clip.yaml", "clip.poster.png"},
         clip.experiment.sha256}};
    const std::string page =
        report_html(figures, dir.path() / "site" / "index.html", {"9.9.9", dir / "out"});
    CHECK(page.find("<div class=\"image strip\"><a href=\"./../out/strip.png\"><img "
                    "src=\"./../out/strip.png\" width=\"1500\" height=\"450\"") !=
          std::string::npos);
    CHECK(page.find("<div class=\"image strip\"><a href=\"./../out/clip.png\"><img") !=
          std::string::npos);
    CHECK(page.find("<a href=\"./../out/strip.png\">PNG</a>") != std::string::npos);
    CHECK(page.find("<video controls loop preload=\"metadata\" "
                    "poster=\"./../out/clip.poster.png\" width=\"320\" height=\"180\"") !=
          std::string::npos);
    // The GIF only as a link: no element that a browser loads names it.
    CHECK(page.find("src=\"./../out/clip.gif\"") == std::string::npos);
    CHECK(page.find("<a href=\"./../out/clip.gif\">GIF</a>") != std::string::npos);
    CHECK(between(page, "<video", "</video>").find("<img") == std::string::npos);
    // The copy beside the figure, not the file read; the first experiment has none.
    CHECK(page.find("<a href=\"./../out/clip.yaml\">experiment (clip.yaml)</a>") !=
          std::string::npos);
    CHECK(page.find("href=\"./../clip.yaml\"") == std::string::npos);
    CHECK(page.find("<a href=\"./../strip.yaml\">experiment (strip.yaml)</a>") !=
          std::string::npos);
}
