// SPDX-License-Identifier: BSD-3-Clause
// The environment cannot hang or crash the program (issue 21, item 8; docs/design.md §1,
// "The environment"): each variable that broke Mesa, Pango, fontconfig or GLib is given
// to a run of a 3D kind, which must end within the time limit, on its own (no signal),
// with the figure a clean environment gives, or with a clear refusal.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "command.hpp"
#include "temp_dir.hpp"

using quartic::test::read_file;
using quartic::test::run_command;
using quartic::test::TempDir;

namespace {

const std::string bin = QUARTIC_REPORT_BIN;

// A polhodes figure small enough to take about a second: text and a 3D view.
constexpr const char* small_polhodes =
    "kind: polhodes\ntitle: Polhodes\nsize: [3, 2]\ndpi: 60\nmoments: [8, 5, 3]\ncount: 3\n"
    "bodies:\n  - {T: 16}\nviews:\n  - {azimuth: 35, elevation: 25}\nsamples: 50\n";

struct Outcome {
    int status;          // the program's; 124 when the time limit killed it
    std::string errors;  // its stderr, the first 4000 bytes
};

// `env ASSIGNMENT quartic-report ARGS`, killed after 60 s, its stderr cut at 4000 bytes so
// that a flood of warnings cannot fill the disk (its writes then fail: it must still end).
Outcome run_with(const std::string& assignment, const std::string& args) {
    const std::string script = "set -o pipefail; env '" + assignment + "' timeout -k 5 60 " + bin +
                               " " + args + " 2>&1 >/dev/null | head -c 4000";
    const auto r = run_command("bash -c \"" + script + "\"");
    return {r.exit_code, r.output};
}

}  // namespace

TEST_CASE("variables that crashed or hung Mesa and Pango give the clean run's figure",
          "[environment][3d]") {
    TempDir dir;
    const auto yaml = dir.write("p.yaml", small_polhodes);
    const auto clean = run_command(bin + " run " + yaml.string() + " -o " + (dir / "clean") +
                                   " --format png --quiet");
    REQUIRE(clean.exit_code == 0);
    const std::string expected = read_file(dir / "clean/p.png");
    REQUIRE_FALSE(expected.empty());
    // Each crashed (SIGSEGV, SIGABRT), hung, or refused to render on the main before.
    const std::vector<std::string> assignments = {
        "MESA_GLSL_VERSION_OVERRIDE=120",
        "MESA_GLSL_VERSION_OVERRIDE=100",
        "MESA_GLSL_VERSION_OVERRIDE=130",
        "MESA_GL_VERSION_OVERRIDE=2.1",
        "MESA_EXTENSION_OVERRIDE=-GL_ARB_framebuffer_object",
        "LP_NATIVE_VECTOR_WIDTH=64",
        "LP_NATIVE_VECTOR_WIDTH=1",
        "DRAW_USE_LLVM=0",
        "GALLIUM_DDEBUG=always",
        "GALLIUM_TRACE=" + (dir / "trace.xml"),
        "GALLIUM_OVERRIDE_CPU_CAPS=nosse",
        "GALLIUM_DRIVER=softpipe",
        "GALLIUM_DRIVER=no-such-driver",
        "PANGOCAIRO_BACKEND=bogus",
        "PANGOCAIRO_BACKEND=win32",
        "FONTCONFIG_FILE=/dev/zero",
        "FONTCONFIG_FILE=/dev/urandom",
        "G_DEBUG=fatal-warnings",
        "LP_NUM_THREADS=100000",
        "MESA_LOADER_DRIVER_OVERRIDE=bogus"};
    for (const std::string& assignment : assignments) {
        const std::string out = dir / ("out-" + std::to_string(&assignment - &assignments[0]));
        const Outcome r =
            run_with(assignment, "run " + yaml.string() + " -o " + out + " --format png --quiet");
        INFO(assignment << ": exit " << r.status << ", stderr: " << r.errors);
        CHECK(r.status == 0);
        CHECK(r.errors.empty());
        CHECK(read_file(out + "/p.png") == expected);
    }
}

TEST_CASE("G_DEBUG cannot turn a library's warning into a crash", "[environment]") {
    // A label font of 10^6 points: Pango warns that it cannot make the font. Whatever the
    // program does with it (refuse, fail naming it), it must not die of the warning.
    TempDir dir;
    dir.write("style.yaml", "font: {label: 1e6}\n");
    const auto yaml = dir.write("big.yaml",
                                "kind: validation\ntitle: big\nstyle: style.yaml\ncases:\n"
                                "  - {sigma: 1, gamma: 1, epsilon: 0.1}\n");
    for (std::string debug : {"fatal-warnings", "fatal_criticals:gc-friendly", "all"}) {
        const Outcome r = run_with("G_DEBUG=" + debug,
                                   "run " + yaml.string() + " -o " + (dir / "out") + " --quiet");
        INFO("G_DEBUG=" << debug << ": exit " << r.status << ", stderr: " << r.errors);
        CHECK((r.status == 0 || r.status == 1 || r.status == 2));
    }
}

TEST_CASE("an animated 3D run without its GL module fails clearly and writes nothing",
          "[environment][3d]") {
    // Such a run loads the module on a thread of its own while the figure builds; that
    // load's failure is reported by the first view, once, as any other run's.
    TempDir dir;
    const auto yaml =
        dir.write("a.yaml",
                  "kind: attitude\nsize: [4, 2]\ndpi: 60\nframes: 2\nanimation: [gif]\n"
                  "animation_frames: 3\nanimation_width: 160\nanimation_height: 90\n"
                  "bodies:\n  - label: T\n    t_handle:\n"
                  "      handle: {mass: 0.1, radius: 0.01, length: 0.1}\n"
                  "      shaft: {mass: 0.1, radius: 0.01, length: 0.06}\n"
                  "    omega: [5, 0.01, 0.01]\n");
    const Outcome r = run_with("QUARTIC_RENDER3D_MODULE=/no/such/dir/x.so",
                               "run " + yaml.string() + " -o " + (dir / "out") + " --quiet");
    INFO("exit " << r.status << ", stderr: " << r.errors);
    CHECK(r.status == 1);
    CHECK(r.errors.find("cannot load the 3D module") != std::string::npos);
    CHECK(r.errors.find("/no/such/dir/x.so: no such file") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(dir / "out/a.gif"));
    CHECK_FALSE(std::filesystem::exists(dir / "out/a.png"));
}
