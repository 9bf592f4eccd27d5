// SPDX-License-Identifier: BSD-3-Clause
// report::Run (report/run.hpp): one run planned, built and written, its arguments given
// typed and named, as api::run gives them.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "report/run.hpp"
#include "support.hpp"

using namespace quartic::report;
using quartic::report::test::TempDir;
namespace fs = std::filesystem;

namespace {

// Counts what the run reports.
struct Counting : RunEvents {
    void started(long f, long fr) override { figures = f, frames = fr; }
    void figure_done() noexcept override { ++done; }
    void progress(std::string_view line) override { lines.emplace_back(line); }
    long figures = -1, frames = -1, done = 0;
    std::vector<std::string> lines;
};

RunSettings one_figure(const TempDir& dir, const fs::path& file) {
    RunSettings s;
    s.files = {file.string()};
    s.output = {"outdir", dir.path() / "out"};
    s.formats.pdf = false;
    return s;
}

}  // namespace

TEST_CASE("a Run writes each figure's set and the report, in order, and says so") {
    TempDir dir;
    const fs::path file = dir.write("arch.yaml", "kind: archetypes\n");
    RunSettings s = one_figure(dir, file);
    s.paper = Destination{"paper", dir.path() / "docs" / "report.pdf"};
    Counting events;
    const RunResult result = Run(s).execute(events);
    const fs::path out = dir.path() / "out";
    CHECK(result.written == std::vector<fs::path>{out / "arch.png", out / "arch.json",
                                                  dir.path() / "docs" / "report.pdf"});
    for (const auto& f : result.written) CHECK(fs::file_size(f) > 0);
    CHECK(result.failures.empty());
    CHECK(events.figures == 1);
    CHECK(events.frames == 0);
    CHECK(events.done == 1);
    REQUIRE(events.lines.size() == 2);
    CHECK(events.lines[0].starts_with("rendered " + file.string() + " -> " + out.string() +
                                      "/{arch.png, arch.json} in "));
    CHECK(events.lines[1] ==
          "assembled " + (dir.path() / "docs" / "report.pdf").string() + " (1 figures)");
}

TEST_CASE("a Run refuses, by the names it was given and before writing, what cannot apply") {
    TempDir dir;
    const fs::path file = dir.write("arch.yaml", "kind: archetypes\n");

    SECTION("an output over its input, named by its destination's name") {
        RunSettings s = one_figure(dir, file);
        s.html = Destination{"html", file};
        try {
            (void)Run(s);
            FAIL("no refusal");
        } catch (const RunRefused& e) {
            CHECK(e.cause == RunRefused::Cause::input);
            CHECK(std::string(e.what()) == "quartic-report run: html: " + file.string() +
                                               " (the HTML page) would overwrite the input " +
                                               file.string() + "\n");
        }
    }
    SECTION("an animation format when nothing animates, named by the formats' name") {
        RunSettings s = one_figure(dir, file);
        s.formats.animation = std::vector<AnimationFormat>{AnimationFormat::gif};
        s.formats_name = "formats";
        try {
            (void)Run(s);
            FAIL("no refusal");
        } catch (const RunRefused& e) {
            CHECK(e.cause == RunRefused::Cause::argument);
            CHECK(
                std::string(e.what()).starts_with("formats: expected an experiment that animates"));
        }
    }
    SECTION("a bad file, with every file's diagnostics") {
        RunSettings s = one_figure(dir, dir.write("bad.yaml", "kind: nonsense\n"));
        try {
            (void)Run(s);
            FAIL("no refusal");
        } catch (const RunRefused& e) {
            CHECK(e.cause == RunRefused::Cause::input);
            CHECK(std::string(e.what()).starts_with((dir.path() / "bad.yaml").string() +
                                                    ":1:7: error: "));
        }
    }
    CHECK_FALSE(fs::exists(dir.path() / "out"));
}

TEST_CASE("standard input is read once: '-' twice is refused by Run and check, unread") {
    const std::string twice = "FILE: expected '-' (standard input) at most once, got it 2 times";
    RunSettings s;
    s.files = {"-", "-"};
    try {
        (void)Run(s);
        FAIL("no refusal");
    } catch (const RunRefused& e) {
        CHECK(e.cause == RunRefused::Cause::argument);
        CHECK(std::string(e.what()) == twice);
    }
    Counting events;
    try {
        (void)check({"-", "-"}, events);
        FAIL("no refusal");
    } catch (const RunRefused& e) {
        CHECK(e.cause == RunRefused::Cause::argument);
        CHECK(std::string(e.what()) == twice);
    }
    CHECK(events.figures == -1);  // refused before it started
}
