// Child processes: the same bytes in another process, module lookup, and that a program
// linking the loader maps libavcodec only once it encodes an MP4.
#include "helpers.hpp"

#include <catch2/catch.hpp>

#include <filesystem>

#include <unistd.h>

using video_test::run_command;

namespace {

const std::string probe = VIDEO_PROBE;

}  // namespace

TEST_CASE("two processes write the same MP4 bytes as this one", "[video][process]") {
    const auto a = run_command(probe + " mp4");
    const auto b = run_command(probe + " mp4");
    INFO(a.output);
    REQUIRE(a.exit_code == 0);
    CHECK(a.output == b.output);
    CHECK(a.output == video_test::hash_line(video_test::mp4_clip()));
}

TEST_CASE("two processes write the same GIF bytes as this one", "[video][process]") {
    const auto a = run_command(probe + " gif");
    const auto b = run_command(probe + " gif");
    INFO(a.output);
    REQUIRE(a.exit_code == 0);
    CHECK(a.output == b.output);
    CHECK(a.output == video_test::hash_line(video_test::gif_clip()));
}

TEST_CASE("libavcodec is mapped only once an MP4 is encoded", "[video][process]") {
    const auto r = run_command(probe + " maps");
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    CHECK(r.output == "before no after yes\n");
}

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

TEST_CASE("the module beside the executable comes first", "[video][process]") {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("video-test-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    fs::copy_file(probe, dir / "video_probe", fs::copy_options::overwrite_existing);
    fs::copy_file(VIDEO_MODULE, dir / "quartic_video_mp4.so", fs::copy_options::overwrite_existing);
    const auto r =
        run_command("env -u QUARTIC_VIDEO_MODULE " + (dir / "video_probe").string() + " module");
    fs::remove_all(dir);
    INFO(r.output);
    CHECK(r.exit_code == 0);
    CHECK(r.output == (dir / "quartic_video_mp4.so").string() + "\n");
}
