// SPDX-License-Identifier: BSD-3-Clause
// What check accepts, run renders within the budget (docs/design.md §3, "Costs"), and
// what it refuses, run refuses alike before drawing anything, with exit 2: 3D targets
// beyond 1 GiB, font sizes FreeType cannot draw, text without the style's fonts.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "run_binary.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using quartic::cli::test::lines;
using quartic::cli::test::run;
using quartic::test::read_file;
using quartic::test::TempDir;

namespace {

bool empty_dir(const fs::path& dir) { return !fs::exists(dir) || fs::is_empty(dir); }

// `quartic-report ARGS` with FONTCONFIG_FILE set (through sh); the exit status, with
// stderr in `err`.
int run_with_fontconfig(const std::string& config, const std::string& args, std::string& err,
                        const TempDir& d) {
    const std::string cmd = "FONTCONFIG_FILE='" + config + "' '" QUARTIC_REPORT_BIN "' " + args +
                            " 2>'" + (d / "stderr") + "' >/dev/null";
    const int st = std::system(cmd.c_str());
    REQUIRE(WIFEXITED(st));
    err = read_file(d / "stderr");
    return WEXITSTATUS(st);
}

}  // namespace

TEST_CASE("check and run refuse a polhodes view beyond the memory budget at 'dpi'",
          "[budget][render3d]") {
    TempDir d;
    // 20 x 20 in at 600 dpi took 5.0 GB and exited 0; 27 x 27 in failed with "incomplete
    // framebuffer" after 2.8 GB (exit 1).
    for (const char* size : {"[20, 20]", "[27, 27]"}) {
        INFO(size);
        const auto file =
            d.write("big.yaml", std::string("kind: polhodes\nsize: ") + size + "\ndpi: 600\n");
        const auto checked = run({"check", file.string()});
        CHECK(checked.status == 2);
        const auto err = lines(checked.err);
        REQUIRE(err.size() == 1);
        CHECK(err[0].rfind(file.string() + ":3:1: error: expected at most 1.07e+09 bytes held at "
                                           "once per experiment",
                           0) == 0);
        CHECK(err[0].find("from 'dpi', 'size', 'views', 'projection'") != std::string::npos);
        const auto ran = run({"run", file.string(), "-o", d / "out"});
        CHECK(ran.status == 2);
        CHECK(lines(ran.err) == err);
        CHECK(empty_dir(d / "out"));
    }
}

TEST_CASE("a style's font size beyond the documented range is refused at its line",
          "[budget][style]") {
    TempDir d;
    // font: {label: 1e6} gave a libfreetype error after a flood of Pango warnings (exit 1).
    const auto style = d.write("huge.yaml", "font: {label: 1e6}\n");
    const auto file = d.write("exp.yaml", "kind: archetypes\nstyle: huge.yaml\n");
    for (const char* command : {"check", "run"}) {
        INFO(command);
        const auto r = std::string(command) == "run" ? run({"run", file.string(), "-o", d / "out"})
                                                     : run({"check", file.string()});
        CHECK(r.status == 2);
        CHECK(lines(r.err) ==
              std::vector<std::string>{
                  style.string() +
                  ":1:15: error: expected a valid value for 'font.label', got 1e6 "
                  "(plot::set_style_value: font.label: bad value \"1e6\" (want a font size from 1 "
                  "to 144 points))"});
        CHECK(empty_dir(d / "out"));
    }
}

TEST_CASE("with no fonts installed, check and run refuse to draw text", "[budget][fonts]") {
    TempDir d;
    // A fontconfig configuration with no font directory: every glyph was a box, exit 0.
    const auto config = d.write("fonts.conf",
                                "<?xml version=\"1.0\"?>\n"
                                "<!DOCTYPE fontconfig SYSTEM \"urn:fontconfig:fonts.dtd\">\n"
                                "<fontconfig><cachedir>" +
                                    (d / "cache") + "</cachedir></fontconfig>\n");
    const auto paper = d.write("paper.yaml", "kind: archetypes\ntitle: Hello\n");
    const auto sans = d.write("sans.yaml", "font: {family: Sans}\n");
    const auto styled = d.write("styled.yaml", "kind: archetypes\nstyle: sans.yaml\n");
    std::string err;
    CHECK(run_with_fontconfig(config.string(), "check '" + paper.string() + "'", err, d) == 2);
    CHECK(err == paper.string() +
                     ": error: expected the paper style's font family 'DejaVu Serif' installed on "
                     "this machine, got no font of it that draws Latin letters (install it, "
                     "Debian's fonts-dejavu-core, or name an installed family in a style sheet, "
                     "'style:')\n");
    CHECK(run_with_fontconfig(config.string(),
                              "run '" + paper.string() + "' -o '" + (d / "out") + "'", err,
                              d) == 2);
    CHECK(err.find("'DejaVu Serif'") != std::string::npos);
    CHECK(empty_dir(d / "out"));
    // The generic alias is listed with no font behind it.
    CHECK(run_with_fontconfig(config.string(), "check '" + styled.string() + "'", err, d) == 2);
    CHECK(err == sans.string() +
                     ":1:16: error: expected a font family installed on this machine, got "
                     "'Sans'\n");
    // With the machine's fonts both draw.
    const auto ok = run({"check", paper.string(), styled.string()});
    CHECK(ok.status == 0);
}
