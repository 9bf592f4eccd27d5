// SPDX-License-Identifier: BSD-3-Clause
// Style sheets: the paper style file reproduces plot::Style's defaults; every mistake
// is reported at its FILE:LINE:COL.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "plot/color.hpp"
#include "report/style_file.hpp"
#include "support.hpp"

using namespace quartic;
using report::test::TempDir;

namespace {

// The single diagnostic of a bad sheet.
std::string diagnostic_of(const std::filesystem::path& file) {
    try {
        (void)report::load_style(file);
    } catch (const report::InputError& e) {
        REQUIRE(e.diagnostics().size() == 1);
        return e.diagnostics().front().to_string();
    }
    FAIL("the style sheet was accepted: " << file);
    return {};
}

}  // namespace

TEST_CASE("the paper style sheet equals the built-in paper style", "[style_file]") {
    const plot::Style sheet = report::load_style(QUARTIC_TEMPLATES "/paper-style.yaml");
    const plot::Style paper;
    CHECK(sheet == paper);
}

TEST_CASE("a sheet changes only the keys it names", "[style_file]") {
    TempDir dir;
    const auto file = dir.write("slides.yaml",
                                "font: {title: 14, label: 12}\n"
                                "lines: {width: 2.5}\n"
                                "cycle: ['#ff0000', blue]\n");
    const plot::Style s = report::load_style(file);
    plot::Style expected;
    expected.font.title = 14;
    expected.font.label = 12;
    expected.lines.width = 2.5;
    CHECK(s.font.title == 14);
    CHECK(s.font.label == 12);
    CHECK(s.lines.width == 2.5);
    CHECK(s.font.tick == expected.font.tick);
    REQUIRE(s.cycle.size() == 2);
    CHECK(s.cycle[0] == plot::parse_color("#ff0000"));
}

TEST_CASE("bad style sheets name the file, line and column", "[style_file]") {
    TempDir dir;
    struct Bad {
        const char* text;
        const char* expect;
    };
    const Bad cases[] = {
        {"font:\n  titel: 12\n",
         ":2:3: error: expected a style key, got unknown key 'titel' (did you mean 'title'?)"},
        {"fonts: {title: 12}\n",
         ":1:1: error: expected a style key, got unknown key 'fonts' (did you mean 'font'?)"},
        {"lines: {width: wide}\n", ":1:16: error: expected a valid value for 'lines.width'"},
        {"font: 12\n", ":1:7: error: expected a mapping under 'font'"},
        {"cycle: red\n", ":1:8: error: expected a list of colours for 'cycle'"},
        {"font: {family: No Such Font Family}\n",
         ":1:16: error: expected a font family installed on this machine"},
        {"- font\n", ":1:1: error: expected a style sheet (a mapping of the style keys"},
        // FreeType fails on a huge size after a flood of Pango warnings (exit 1).
        {"font: {label: 1e6}\n",
         ":1:15: error: expected a valid value for 'font.label', got "
         "1e6 (plot::set_style_value: font.label: bad value \"1e6\" "
         "(want a font size from 1 to 144 points))"},
        {"font:\n  suptitle: 145\n", ":2:13: error: expected a valid value for 'font.suptitle'"},
        {"font: {tick: 0.5}\n", ":1:14: error: expected a valid value for 'font.tick'"},
    };
    int i = 0;
    for (const Bad& bad : cases) {
        const auto file = dir.write("bad" + std::to_string(i++) + ".yaml", bad.text);
        const std::string message = diagnostic_of(file);
        INFO(message);
        CHECK(message.starts_with(file.string()));
        CHECK(message.find(bad.expect) != std::string::npos);
    }
}

TEST_CASE("a style that names a file which is not a style sheet quotes none of it",
          "[style_file]") {
    TempDir dir;
    // passwd-like lines (one plain scalar), shadow-like ones (a mapping of keys ending in
    // ':'), KEY: value lines, and YAML whose refusals would quote it (an anchor, a tag, a
    // duplicate key, an escaped control character).
    const std::string secret = "s3cr3t-h4sh";
    const std::vector<std::string> texts{
        "root:x:0:0:" + secret + ":/root:/bin/bash\ndaemon:x:1:1:daemon:/usr/sbin\n",
        "root:$6$" + secret + ":20228:0:99999:7::\nbin:*:20228:0:99999:7::\n",
        "PASSWORD: " + secret + "\nUSER_" + secret + ": x\n",
        "font: &" + secret + " {}\n",
        "font: !" + secret + " {}\n",
        secret + ": 1\n" + secret + ": 2\n",
        "text: \"" + secret + "\\x07\"\n",
    };
    int i = 0;
    for (const std::string& text : texts) {
        const auto file = dir.write("not-a-style" + std::to_string(i++), text);
        INFO(text);
        try {
            (void)report::load_style(file);
            FAIL("accepted");
        } catch (const report::InputError& e) {
            const std::string message = e.what();
            INFO(message);
            CHECK(message.starts_with(file.string()));
            CHECK(message.find(secret) == std::string::npos);
            CHECK(message.find("root") == std::string::npos);
        }
    }
    CHECK(diagnostic_of(dir.write("passwd", texts[0]))
              .find(":1:1: error: expected a style sheet (a mapping of the style keys font, ") !=
          std::string::npos);
}
