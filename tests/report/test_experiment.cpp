// SPDX-License-Identifier: BSD-3-Clause
#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <optional>
#include <regex>
#include <sstream>

#include <fmt/format.h>

#include "report/experiment.hpp"
#include "support.hpp"

using namespace quartic::report;
using quartic::report::test::TempDir;
namespace fs = std::filesystem;
namespace core = quartic::core;

namespace {

const fs::path tests_dir = QUARTIC_REPORT_TESTS;
const fs::path templates_dir = QUARTIC_TEMPLATES;

// "# expect: L:C: phrase" (or "# expect: -: phrase" for a diagnostic without a
// position), read from the file itself or, for a file that cannot hold a comment,
// from NAME.expect beside it.
struct Expectation {
    Position at;
    std::string phrase;
};

std::vector<Expectation> expectations(const fs::path& file) {
    fs::path source = file;
    source += ".expect";
    if (!fs::exists(source)) source = file;
    std::ifstream in(source, std::ios::binary);
    const std::regex line_re(R"(^# expect: (?:(\d+):(\d+)|-): (.+)$)");
    std::vector<Expectation> out;
    std::string line;
    std::smatch m;
    while (std::getline(in, line))
        if (std::regex_match(line, m, line_re))
            out.push_back(
                {m[1].matched ? Position{std::stoi(m[1]), std::stoi(m[2])} : Position{}, m[3]});
    return out;
}

std::vector<Diagnostic> diagnostics_of(const fs::path& file) {
    try {
        load_experiment(file);
    } catch (const InputError& e) {
        return e.diagnostics();
    }
    return {};
}

std::string listing(const std::vector<Diagnostic>& ds) {
    std::string out;
    for (const auto& d : ds) out += d.to_string() + "\n";
    return out;
}

std::vector<fs::path> yaml_files(const fs::path& dir) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".yaml") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

// The one diagnostic a generated file must give.
void check_single(const fs::path& file, Position at, const std::string& phrase) {
    const auto got = diagnostics_of(file);
    INFO(listing(got));
    REQUIRE(got.size() == 1);
    CHECK(got[0].file == file.string());
    CHECK(got[0].position == at);
    CHECK(got[0].message.find(phrase) != std::string::npos);
}

}  // namespace

TEST_CASE("every file of the bad corpus is refused with its expected diagnostics",
          "[experiment][corpus]") {
    const auto files = yaml_files(tests_dir / "bad");
    REQUIRE(files.size() >= 30);
    for (const auto& file : files) {
        DYNAMIC_SECTION(file.filename().string()) {
            const auto want = expectations(file);
            REQUIRE_FALSE(want.empty());
            const auto got = diagnostics_of(file);
            INFO(listing(got));
            CHECK(got.size() == want.size());
            for (const auto& w : want) {
                INFO("expected at " << w.at.line << ":" << w.at.column << ": " << w.phrase);
                CHECK(std::any_of(got.begin(), got.end(), [&](const Diagnostic& d) {
                    return d.position == w.at && d.message.find(w.phrase) != std::string::npos;
                }));
            }
            for (const auto& d : got) CHECK(d.to_string().rfind(file.string() + ":", 0) == 0);
        }
    }
}

TEST_CASE("huge and odd inputs generated at test time are refused", "[experiment][corpus]") {
    const TempDir dir;
    SECTION("a 10 MB file") {
        std::string text = "kind: archetypes\n";
        while (text.size() < 10'000'000) text += "# padding padding padding padding padding\n";
        check_single(dir.write("huge.yaml", text), {},
                     fmt::format("expected a file of at most 1048576 bytes (experiment files are "
                                 "at most 1 MiB), got {} bytes",
                                 text.size()));
    }
    SECTION("100 000 nested brackets") {
        const auto file =
            dir.write("deep.yaml", "kind: archetypes\nsamples: " + std::string(100000, '[') + "\n");
        // Level 1 is the top mapping; yaml-cpp reads each unclosed '[' after the first as
        // a list and a compact mapping (two levels), so level 65 opens at column 10 + 32.
        check_single(file, {2, 42}, "expected at most 64 levels of nesting");
    }
    SECTION("an alias bomb") {
        std::string bomb = "kind: archetypes\na0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
        for (int level = 1; level <= 30; ++level) {
            bomb += fmt::format("a{0}: &a{0} [*a{1}, *a{1}, *a{1}, *a{1}, *a{1}, *a{1}]\n", level,
                                level - 1);
        }
        const auto got = diagnostics_of(dir.write("bomb.yaml", bomb));
        INFO(listing(got));
        REQUIRE(got.size() == 21);
        CHECK(got[0].position == Position{2, 5});
        CHECK(got[0].message == "expected plain values (no anchors or aliases), got anchor '&a0'");
        CHECK(got[20].message.find("expected at most 20 errors per file") == 0);
    }
    SECTION("a directory instead of a file") {
        check_single(dir.path(), {}, "expected a YAML file, got a directory");
    }
    SECTION("a missing path") {
        check_single(dir.path() / "nowhere" / "exp.yaml", {},
                     "expected a YAML file, got no such file or directory");
    }
    // docs/design.md §3, "Costs": text shaping. A letter and 1e5 accents rendered for
    // minutes while check said ok in 0.18 s.
    SECTION("a title of a letter and 100 000 combining accents") {
        std::string accents;
        for (int i = 0; i < 100000; ++i) accents += "\u0301";
        check_single(dir.write("accents.yaml", "kind: archetypes\ntitle: \"a" + accents + "\"\n"),
                     {2, 8},
                     "expected text with at most 30 combining marks in a row (stream-safe, "
                     "Unicode UAX #15), got 100000");
    }
    SECTION("thirty combining marks in a row, on every letter, are text") {
        std::string title;
        for (int i = 0; i < 1000; ++i) {
            title += "a";
            for (int m = 0; m < 30; ++m) title += "\xcc\x81";  // U+0301 in UTF-8
        }
        CHECK_NOTHROW(load_experiment(
            dir.write("marks.yaml", "kind: archetypes\ntitle: \"" + title + "\"\n")));
    }
    SECTION("a long title drawn again by each of 2000 animation frames") {
        const std::string animated =
            "kind: attitude\nbodies:\n  - {moments: [3, 2, 1], omega: [1, 0.5, -0.7]}\n"
            "animation: [gif]\nanimation_frames: 2000\nanimation_width: 64\n"
            "animation_height: 64\ntitle: ";
        // 4e-6 s a code point, 2004 drawings: 64 s for 8000, 32 s for 4000.
        check_single(dir.write("long.yaml", animated + std::string(8000, 'x') + "\n"), {8, 1},
                     "expected at most 60 seconds of text shaping per experiment (about a minute "
                     "and 1 GiB on two cores), got an estimated 64.1 from 'title', 'bodies', "
                     "'caption', 'animation_frames'");
        CHECK_NOTHROW(load_experiment(dir.write("short.yaml", animated + std::string(4000, 'x'))));
    }
    SECTION("thirty unknown keys stop at the cap") {
        std::string text = "kind: wick\n";
        for (int i = 0; i < 30; ++i) text += fmt::format("unknown{}: 1\n", i);
        const auto got = diagnostics_of(dir.write("keys.yaml", text));
        REQUIRE(got.size() == 21);
        CHECK(got[0].position == Position{2, 1});
        CHECK(got[19].position == Position{21, 1});
    }
}

TEST_CASE("defaults of an archetypes experiment", "[experiment]") {
    const fs::path file = tests_dir / "good" / "archetypes-defaults.yaml";
    const Experiment e = load_experiment(file);
    CHECK(e.kind() == "archetypes");
    CHECK(e.name == "archetypes-defaults");
    CHECK(e.file == file);
    CHECK(e.directory == tests_dir / "good");
    CHECK(e.figure.title.empty());
    CHECK(e.figure.width_in == 10);
    CHECK(e.figure.height_in == 6);
    CHECK(e.figure.dpi == 150);
    CHECK(e.figure.tolerance == 1e-9);
    CHECK_FALSE(e.figure.style);
    const auto& spec = std::get<ArchetypesSpec>(e.spec);
    CHECK(spec.q_range == Interval{-1.5, 1.5});
    CHECK(spec.v_range == Interval{-1, 1});
    CHECK(spec.samples == 400);
}

TEST_CASE("the oscillatory validation figure: twelve cases and their regimes", "[experiment]") {
    const Experiment e = load_experiment(tests_dir / "good" / "validation-oscillatory.yaml");
    CHECK(e.kind() == "validation");
    CHECK(e.figure.title == "Spectral series against RK4");
    CHECK(e.figure.author == "quartic-report tests");
    const auto& spec = std::get<ValidationSpec>(e.spec);
    REQUIRE(spec.cases.size() == 12);
    CHECK(spec.periods == 1);
    CHECK(spec.samples == 400);
    CHECK(spec.markers == 33);
    CHECK(spec.columns == 3);
    CHECK_FALSE(spec.dt);
    // docs/design.md §2: the regimes of the bound archetypes by energy.
    struct Want {
        int sigma, gamma;
        double eps;
        int spectral_class;
        core::Regime regime;
    };
    const Want want[] = {
        {1, 1, 0.1, 1, core::Regime::odd},         {1, 1, 0.5, 1, core::Regime::odd},
        {1, 1, 1, 1, core::Regime::odd},           {1, -1, -0.25, 1, core::Regime::even_dc},
        {1, -1, -0.001, 1, core::Regime::even_dc}, {1, -1, 0.001, 1, core::Regime::odd},
        {1, 0, 0.1, 1, core::Regime::odd},         {1, 0, 0.5, 1, core::Regime::odd},
        {1, 0, 1, 1, core::Regime::odd},           {-1, 1, 0.25, 2, core::Regime::odd},
        {-1, 1, 0.49, 2, core::Regime::odd},       {-1, 1, 0.499, 2, core::Regime::odd},
    };
    for (std::size_t i = 0; i < 12; ++i) {
        const ValidationCase& c = spec.cases[i];
        INFO("case " << i + 1);
        CHECK(c.backbone);
        // eq:quartic_backbone as eq:quartic_physical: c4 = σ/2, c2 = γ, E = ε.
        CHECK(c.quartic.c4 == want[i].sigma / 2.0);
        CHECK(c.quartic.c2 == want[i].gamma);
        CHECK(c.energy == want[i].eps);
        CHECK_FALSE(c.start);
        CHECK(c.kind.archetype == core::Archetype{want[i].sigma, want[i].gamma});
        CHECK(c.kind.spectral_class == want[i].spectral_class);
        CHECK(c.kind.regime == want[i].regime);
        CHECK(c.position == Position{static_cast<int>(8 + i), 5});
    }
    CHECK(spec.cases[3].label == "trapped");
}

TEST_CASE("validation cases in physical units and from any state", "[experiment]") {
    const Experiment e = load_experiment(tests_dir / "good" / "validation-physical.yaml");
    const auto& spec = std::get<ValidationSpec>(e.spec);
    REQUIRE(spec.cases.size() == 4);
    CHECK(spec.periods == 2.5);
    CHECK(spec.samples == 200);
    CHECK(spec.markers == 0);
    REQUIRE(spec.dt);
    CHECK(*spec.dt == 1e-3);
    CHECK(spec.columns == 2);
    CHECK(e.figure.width_in == 8);
    CHECK(e.figure.height_in == 5);
    CHECK(e.figure.dpi == 100);
    CHECK(e.figure.tolerance == 1e-7);

    const ValidationCase& a = spec.cases[0];  // {c4: 2, c2: -3, energy: -0.5}
    CHECK_FALSE(a.backbone);
    CHECK(a.quartic.c4 == 2);
    CHECK(a.quartic.c2 == -3);
    CHECK(a.energy == -0.5);
    // U = 2x⁴ - 3x² has its minimum -c2²/(4 c4) = -9/8 < -0.5 < 0: trapped in one well.
    CHECK(a.kind.regime == core::Regime::even_dc);

    const ValidationCase& b = spec.cases[1];  // {c4: 1, c2: -1, x0: 1, v0: 0.5}
    REQUIRE(b.start);
    CHECK(b.start->x0 == 1);
    CHECK(b.start->v0 == 0.5);
    CHECK(b.energy == 0.125 + 1 - 1);  // v0²/2 + c4 x0⁴ + c2 x0²
    CHECK(b.kind.regime == core::Regime::odd);

    const ValidationCase& c = spec.cases[2];  // {sigma: -1, gamma: 1, x0: 0.5, v0: -0.25}
    CHECK(c.backbone);
    CHECK(c.energy == 0.03125 - 0.03125 + 0.25);  // v0²/2 - x0⁴/2 + x0²
    CHECK(c.kind.spectral_class == 2);
    CHECK(c.label == "inside the barriers");

    const ValidationCase& d = spec.cases[3];  // {c4: 0, c2: 2, energy: 1}: harmonic
    CHECK(d.kind.regime == core::Regime::harmonic);
    CHECK(d.kind.spectral_class == 0);
}

TEST_CASE("separatrix and wick experiments", "[experiment]") {
    const Experiment s = load_experiment(tests_dir / "good" / "separatrix.yaml");
    const auto& sep = std::get<SeparatrixSpec>(s.spec);
    REQUIRE(sep.cases.size() == 3);
    CHECK(sep.cases[0].archetype == core::Archetype{1, -1});
    CHECK(sep.cases[1].archetype == core::Archetype{-1, 1});
    CHECK(sep.cases[2].archetype == core::Archetype{-1, 1});
    CHECK_FALSE(sep.cases[2].backbone);
    CHECK(sep.cases[2].quartic.c4 == -2);
    CHECK(sep.cases[2].quartic.c2 == 0.5);
    CHECK(sep.t_end == 12);
    CHECK(s.figure.width_in == 6);  // the separatrix default size
    CHECK(s.figure.height_in == 4);

    const Experiment w = load_experiment(tests_dir / "good" / "wick.yaml");
    const auto& wick = std::get<WickSpec>(w.spec);
    CHECK(wick.t_range == Interval{-3, 5});
    CHECK(wick.y_range == Interval{-2, 2});
    CHECK(wick.energy == 0.5);
    CHECK(wick.samples == 300);
    CHECK(wick.markers == 21);
    CHECK(w.figure.width_in == 10);
    CHECK(w.figure.height_in == 5);
    REQUIRE(w.figure.style);
    CHECK(*w.figure.style == tests_dir / "good" / "styles" / "plain.yaml");
    CHECK(w.figure.caption == "Real and imaginary time.\nBounce and transit.\n");
}

TEST_CASE("CRLF line ends, a byte-order mark and UTF-8 text load", "[experiment]") {
    const TempDir dir;
    const auto file = dir.write("crlf.yaml",
                                "\xEF\xBB\xBFkind: wick\r\ntitle: \"Ω0 = √2\"\r\n"
                                "energy: 2\r\n");
    const Experiment e = load_experiment(file);
    CHECK(e.figure.title == "Ω0 = √2");
    CHECK(std::get<WickSpec>(e.spec).energy == 2);
    CHECK(e.directory == dir.path());
}

TEST_CASE("the good files and the starter templates load cleanly", "[experiment]") {
    auto files = yaml_files(tests_dir / "good");
    REQUIRE(files.size() >= 5);
    const auto starters = yaml_files(templates_dir);
    std::size_t count = 0;
    for (const auto& f : starters)
        if (f.filename().string().rfind("starter-", 0) == 0) {
            files.push_back(f);
            ++count;
        }
    CHECK(count == kind_names().size());  // each kind's starter: tests/report/kinds
    for (const auto& f : files) {
        INFO(f.string());
        CHECK_NOTHROW(load_experiment(f));
    }
}

TEST_CASE("parse_experiment refuses and accepts exactly what load_experiment does",
          "[experiment][corpus]") {
    auto files = yaml_files(tests_dir / "bad");
    for (const auto& f : yaml_files(tests_dir / "good")) files.push_back(f);
    for (const auto& file : files) {
        INFO(file.string());
        std::ifstream in(file, std::ios::binary);
        const std::string text{std::istreambuf_iterator<char>(in), {}};
        std::vector<Diagnostic> parsed;
        std::optional<Experiment> e;
        try {
            e = parse_experiment(text, file);
        } catch (const InputError& error) {
            parsed = error.diagnostics();
        }
        CHECK(listing(parsed) == listing(diagnostics_of(file)));
        if (e) {
            CHECK(e->name == file.stem().string());
            CHECK(e->directory == file.parent_path());
            CHECK(e->kind() == load_experiment(file).kind());
        }
    }
}

TEST_CASE("InputError::what lists every diagnostic, one per line", "[experiment]") {
    const fs::path file = tests_dir / "bad" / "many-errors.yaml";
    try {
        load_experiment(file);
        FAIL("no InputError");
    } catch (const InputError& e) {
        std::istringstream lines(e.what());
        std::string line;
        int n = 0;
        while (std::getline(lines, line)) {
            CHECK(line.rfind(file.string() + ":", 0) == 0);
            CHECK(line.find(": error: expected ") != std::string::npos);
            ++n;
        }
        CHECK(n == 4);
    }
}
