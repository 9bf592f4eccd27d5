// SPDX-License-Identifier: BSD-3-Clause
// Child processes: determinism across processes, the GALLIUM_DRIVER trap, module lookup,
// and that linking the loader does not load libOSMesa.
#include "helpers.hpp"
#include "relative_module.hpp"
#include "sample_scene.hpp"
#include "temp_dir.hpp"

#include "render3d/renderer.hpp"

#include <catch2/catch.hpp>

#include <cinttypes>
#include <cstdio>
#include <filesystem>

using render3d_test::run_command;

namespace {

const std::string probe = RENDER3D_PROBE;

std::string in_process_hash() {
    quartic::render3d::Image image =
        quartic::render3d::render(render3d_test::sample_scene(), {320, 240, 4});
    char text[64];
    std::snprintf(text, sizeof text, "320x240 %016" PRIx64 "\n", render3d_test::image_hash(image));
    return text;
}

}  // namespace

TEST_CASE("two processes render the same bytes as this one", "[render3d][process]") {
    auto first = run_command(probe + " hash");
    auto second = run_command(probe + " hash");
    INFO(first.output);
    REQUIRE(first.exit_code == 0);
    REQUIRE(second.exit_code == 0);
    REQUIRE(first.output == second.output);
    REQUIRE(first.output == in_process_hash());
    // llvmpipe's tiles are independent: its thread count does not change a byte.
    for (std::string threads : {"0", "1", "3"}) {
        auto r = run_command("env LP_NUM_THREADS=" + threads + " " + probe + " hash");
        INFO("LP_NUM_THREADS=" << threads << ": " << r.output);
        REQUIRE(r.output == first.output);
    }
}

TEST_CASE("context creation survives GALLIUM_DRIVER unset or unknown", "[render3d][process]") {
    std::string expected = in_process_hash();
    for (std::string env : {"env -u GALLIUM_DRIVER", "env GALLIUM_DRIVER=no-such-driver",
                            "env GALLIUM_DRIVER=", "env GALLIUM_DRIVER=llvmpipe"}) {
        auto r = run_command(env + " " + probe + " hash");
        INFO(env << ": " << r.output);
        REQUIRE(r.exit_code == 0);
        REQUIRE(r.output == expected);
    }
}

TEST_CASE("a missing module is a clear error", "[render3d][process]") {
    auto r = run_command("env QUARTIC_RENDER3D_MODULE=/no/such/dir/x.so " + probe + " hash");
    INFO(r.output);
    REQUIRE(r.exit_code == 1);
    REQUIRE(r.output.find("cannot load the 3D module") != std::string::npos);
    REQUIRE(r.output.find("/no/such/dir/x.so: no such file") != std::string::npos);
    auto junk = run_command("env QUARTIC_RENDER3D_MODULE=" + probe + " " + probe + " hash");
    INFO(junk.output);
    REQUIRE(junk.exit_code == 1);
    REQUIRE(junk.output.find("cannot load the 3D module") != std::string::npos);
}

TEST_CASE("a relative QUARTIC_RENDER3D_MODULE is the file in the current directory",
          "[render3d][process]") {
    const auto run =
        quartic::test::run_with_relative_module(probe, RENDER3D_MODULE, "QUARTIC_RENDER3D_MODULE");
    INFO(run.result.output);
    REQUIRE(run.result.exit_code == 0);
    REQUIRE(run.result.output == run.expected + "\n");
    // A missing one: the message names the absolute path looked for.
    const quartic::test::TempDir dir;
    auto missing = run_command("cd '" + dir.path().string() +
                               "' && env QUARTIC_RENDER3D_MODULE=none.so " + probe + " module");
    INFO(missing.output);
    REQUIRE(missing.exit_code == 1);
    REQUIRE(missing.output.find((dir / "none.so") + ": no such file") != std::string::npos);
}

// A copy of the probe outside the build tree, laid out as `install` lays out the command
// (PREFIX/INSTALL_BINDIR/, the module in PREFIX/INSTALL_MODULEDIR/ when `with_module`).
struct InstalledProbe {
    std::filesystem::path prefix =
        std::filesystem::temp_directory_path() / ("render3d-test-" + std::to_string(::getpid()));
    std::filesystem::path module = prefix / INSTALL_MODULEDIR / "quartic_render3d_gl.so";
    explicit InstalledProbe(bool with_module) {
        namespace fs = std::filesystem;
        fs::create_directories(prefix / INSTALL_BINDIR);
        fs::copy_file(probe, prefix / INSTALL_BINDIR / "render3d_probe");
        if (!with_module) return;
        fs::create_directories(module.parent_path());
        fs::copy_file(RENDER3D_MODULE, module);
    }
    ~InstalledProbe() { std::filesystem::remove_all(prefix); }
    render3d_test::CommandResult run(const std::string& args) const {
        return run_command("env -u QUARTIC_RENDER3D_MODULE " +
                           (prefix / INSTALL_BINDIR / "render3d_probe").string() + " " + args);
    }
};

TEST_CASE("an installed program loads the installed module", "[render3d][process]") {
    const InstalledProbe installed(true);
    auto r = installed.run("module");
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    REQUIRE(r.output == installed.module.string() + "\n");
}

TEST_CASE("an installed program never falls back on the build tree's module",
          "[render3d][process]") {
    const InstalledProbe installed(false);
    auto r = installed.run("module");
    INFO(r.output);
    REQUIRE(r.exit_code == 1);
    REQUIRE(r.output.find(installed.module.string() + ": no such file") != std::string::npos);
    REQUIRE(r.output.find(RENDER3D_MODULE) == std::string::npos);
}

TEST_CASE("libOSMesa is loaded only on the first render", "[render3d][process]") {
    auto r = run_command(probe + " maps");
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    REQUIRE(r.output == "before no after yes\n");
}
