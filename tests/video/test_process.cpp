// SPDX-License-Identifier: BSD-3-Clause
// Child processes: the same bytes in another process, module lookup, and that a program
// linking the loader maps libavcodec only once it encodes an MP4.
#include "helpers.hpp"
#include "relative_module.hpp"

#include <catch2/catch.hpp>

#include <filesystem>

#include <unistd.h>

using video_test::run_command;

namespace {

const std::string probe = VIDEO_PROBE;

}  // namespace

#ifdef VIDEO_MODULE
TEST_CASE("two processes write the same MP4 bytes as this one", "[video][process]") {
    const auto a = run_command(probe + " mp4");
    const auto b = run_command(probe + " mp4");
    INFO(a.output);
    REQUIRE(a.exit_code == 0);
    CHECK(a.output == b.output);
    CHECK(a.output == video_test::hash_line(video_test::mp4_clip()));
}

#endif

TEST_CASE("two processes write the same GIF bytes as this one", "[video][process]") {
    const auto a = run_command(probe + " gif");
    const auto b = run_command(probe + " gif");
    INFO(a.output);
    REQUIRE(a.exit_code == 0);
    CHECK(a.output == b.output);
    CHECK(a.output == video_test::hash_line(video_test::gif_clip()));
}

#ifdef VIDEO_MODULE
TEST_CASE("libavcodec is mapped only once an MP4 is encoded", "[video][process]") {
    const auto r = run_command(probe + " maps");
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    CHECK(r.output == "before no after yes\n");
}

TEST_CASE("an MP4 encoder loads libav when it opens, not when it is made", "[video][process]") {
    // So that a caller opens it while the first frames are drawn (AnimationWriter::open).
    const auto r = run_command(probe + " open");
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    CHECK(r.output == "made no opened yes\n");
}

#endif

TEST_CASE("a missing module is a clear error", "[video][process]") {
    const auto r = run_command("env QUARTIC_VIDEO_MODULE=/no/such/dir/x.so " + probe + " mp4");
    INFO(r.output);
    CHECK(r.exit_code == 1);
    CHECK(r.output.find("cannot load the MP4 module") != std::string::npos);
    CHECK(r.output.find("/no/such/dir/x.so: no such file") != std::string::npos);
    const auto junk = run_command("env QUARTIC_VIDEO_MODULE=" + probe + " " + probe + " mp4");
    INFO(junk.output);
    CHECK(junk.exit_code == 1);
    CHECK(junk.output.find("cannot load the MP4 module") != std::string::npos);
    // GIFs need no module.
    const auto gif = run_command("env QUARTIC_VIDEO_MODULE=/no/such/dir/x.so " + probe + " gif");
    CHECK(gif.exit_code == 0);
}

#ifdef VIDEO_MODULE
TEST_CASE("a relative QUARTIC_VIDEO_MODULE is the file in the current directory",
          "[video][process]") {
    const auto run =
        quartic::test::run_with_relative_module(probe, VIDEO_MODULE, "QUARTIC_VIDEO_MODULE");
    INFO(run.result.output);
    CHECK(run.result.exit_code == 0);
    CHECK(run.result.output == run.expected + "\n");
}

TEST_CASE("an installed program loads the installed module, and only that one",
          "[video][process]") {
    namespace fs = std::filesystem;
    // The probe laid out as `install` lays out the command, outside the build tree.
    const fs::path prefix =
        fs::temp_directory_path() / ("video-test-" + std::to_string(::getpid()));
    const fs::path module = prefix / INSTALL_MODULEDIR / "quartic_video_mp4.so";
    fs::create_directories(prefix / INSTALL_BINDIR);
    fs::copy_file(probe, prefix / INSTALL_BINDIR / "video_probe");
    const std::string command = "env -u QUARTIC_VIDEO_MODULE " +
                                (prefix / INSTALL_BINDIR / "video_probe").string() + " module";
    const auto without = run_command(command);
    fs::create_directories(module.parent_path());
    fs::copy_file(VIDEO_MODULE, module);
    const auto with = run_command(command);
    fs::remove_all(prefix);
    INFO(without.output);
    CHECK(without.exit_code == 1);
    CHECK(without.output.find(module.string() + ": no such file") != std::string::npos);
    CHECK(without.output.find(VIDEO_MODULE) == std::string::npos);
    INFO(with.output);
    CHECK(with.exit_code == 0);
    CHECK(with.output == module.string() + "\n");
}
#endif
