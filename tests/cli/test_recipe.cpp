// SPDX-License-Identifier: BSD-3-Clause
// quartic-report recipe: every figure of figures/ carries its experiment in its PNG and
// its JSON, the recipe is the file's text byte for byte, and running the recipe gives the
// same PNG and JSON; files without a recipe are refused with exit 2.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "command.hpp"
#include "run_binary.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using quartic::cli::test::run;
using quartic::test::read_file;
using quartic::test::TempDir;

TEST_CASE("recipe: each figure's PNG and JSON give its experiment back, and it remakes them",
          "[run][recipe][3d]") {
    std::vector<std::string> files;
    for (const auto& entry : fs::directory_iterator(QUARTIC_FIGURES))
        if (entry.path().extension() == ".yaml") files.push_back(entry.path().string());
    std::sort(files.begin(), files.end());
    REQUIRE(files.size() >= 10);
    TempDir first, again;
    std::vector<std::string> args{"run"};
    args.insert(args.end(), files.begin(), files.end());
    args.insert(args.end(), {"-o", first.path().string(), "--format", "png", "--quiet"});
    REQUIRE(run(args).status == 0);
    std::vector<std::string> recipes{"run"};
    for (const std::string& f : files) {
        const std::string name = fs::path(f).stem().string();
        INFO(name);
        const std::string text = read_file(f);
        for (const char* ext : {".png", ".json"}) {
            const auto r = run({"recipe", first / (name + ext)});
            CHECK(r.status == 0);
            CHECK(r.out == text);
        }
        // The recipe as a file of the same name elsewhere.
        const auto r = run({"recipe", first / (name + ".png")});
        std::ofstream(again / (name + ".yaml"), std::ios::binary) << r.out;
        recipes.push_back(again / (name + ".yaml"));
    }
    recipes.insert(recipes.end(), {"-o", (again / "out"), "--format", "png", "--quiet"});
    REQUIRE(run(recipes).status == 0);
    for (const std::string& f : files) {
        const std::string name = fs::path(f).stem().string();
        INFO(name);
        for (const char* ext : {".png", ".json"})
            CHECK(read_file(fs::path(again / "out") / (name + ext)) ==
                  read_file(first / (name + ext)));
    }
}

TEST_CASE("recipe: a PNG without one, a cut PNG, a PDF, a JSON not ours: exit 2", "[recipe]") {
    TempDir dir;
    REQUIRE(
        run({"run", QUARTIC_FIGURES "/fig1-archetypes.yaml", "-o", dir.path().string(), "--quiet"})
            .status == 0);
    const std::string png = read_file(dir / "fig1-archetypes.png");
    std::ofstream(dir / "cut.png", std::ios::binary) << png.substr(0, png.size() / 2);
    std::ofstream(dir / "other.json") << "{\"name\": \"x\"}\n";
    struct Case {
        std::string file, phrase;
    };
    std::vector<Case> cases{
        {dir / "cut.png", "cut short"},
        {dir / "fig1-archetypes.pdf", "expected a PNG or JSON file written by quartic-report run"},
        {dir / "other.json", "without provenance.experiment"},
        {dir / "missing.png", "expected a readable file, got no such file"},
    };
    // A PNG of someone else's: poppler's rendering of the PDF.
    if (quartic::test::run_command("pdftoppm -png -r 10 -singlefile '" +
                                   (dir / "fig1-archetypes.pdf") + "' '" + (dir / "poppler") + "'")
            .exit_code == 0)
        cases.push_back({dir / "poppler.png", "without its experiment"});
    for (const Case& c : cases) {
        const auto r = run({"recipe", c.file});
        INFO(c.file << ": " << r.err);
        CHECK(r.status == 2);
        CHECK(r.out.empty());
        CHECK(r.err.find(c.file) != std::string::npos);
        CHECK(r.err.find(c.phrase) != std::string::npos);
    }
}
