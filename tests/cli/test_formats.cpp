// SPDX-License-Identifier: BSD-3-Clause
// quartic-report run --format and the progress bar, through the built binary: --format
// names the whole set of files (animations included), the clash check knows the
// animation files, and the bar appears on a terminal only.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "command.hpp"
#include "run_binary.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using quartic::cli::test::run;
using quartic::test::TempDir;

namespace {

// A small attitude experiment NAME.yaml; `extra` adds keys (an animation list).
fs::path clip_file(const TempDir& dir, const std::string& extra, int width = 160,
                   const std::string& name = "clip") {
    const fs::path file = dir / (name + ".yaml");
    std::ofstream(file) << "kind: attitude\n"
                           "bodies:\n"
                           "  - {moments: [3, 2, 1], omega: [1, 0.5, -0.7]}\n"
                           "frames: 2\n"
                           "omega_row: false\n"
                           "animation_frames: 6\n"
                           "animation_fps: 12\n"
                           "animation_width: "
                        << width
                        << "\n"
                           "animation_height: 96\n"
                        << extra;
    return file;
}

std::set<std::string> names_in(const fs::path& dir) {
    std::set<std::string> names;
    if (fs::exists(dir))
        for (const auto& entry : fs::directory_iterator(dir))
            names.insert(entry.path().filename().string());
    return names;
}

// The frame count and size of the first video stream, as ffprobe reads them: "6,160,96".
std::string probe(const fs::path& file) {
    const auto r = quartic::test::run_command(
        "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
        "stream=nb_read_frames,width,height -of csv=p=0 '" +
        file.string() + "' 2>/dev/null");
    std::string s = r.output;
    s.erase(std::remove(s.begin(), s.end(), '\n'), s.end());
    return s;
}

}  // namespace

TEST_CASE("run --format gif,mp4: the JSON and the animations of a YAML that asks for none",
          "[run][format][3d][mp4]") {
    TempDir in, out;
    const fs::path yaml = clip_file(in, "");
    const auto r = run({"run", yaml.string(), "-o", out.path().string(), "--format", "gif,mp4"});
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK(names_in(out.path()) == std::set<std::string>{"clip.json", "clip.gif", "clip.mp4"});
    const std::string json = quartic::test::read_file(out / "clip.json");
    CHECK(json.find("\"clip.gif\"") != std::string::npos);
    CHECK(json.find("\"clip.mp4\"") != std::string::npos);
    if (std::system("ffprobe -version > /dev/null 2>&1") != 0) {
        WARN("ffprobe (Debian ffmpeg) is not installed: the decode check is skipped");
        return;
    }
    // ffprobe reports width,height,frames for the MP4 stream (csv in -show_entries order).
    for (const char* name : {"clip.gif", "clip.mp4"}) {
        INFO(name);
        const std::string p = probe(out / name);
        CHECK(p.find("160,96") != std::string::npos);
        CHECK(p.ends_with(",6"));
    }
}

TEST_CASE("run --format png writes no animation, and without --format the YAML's own list",
          "[run][format][3d]") {
    TempDir in;
    const fs::path yaml = clip_file(in, "animation: [gif]\n");
    {
        TempDir out;
        const auto r = run({"run", yaml.string(), "-o", out.path().string(), "--format", "png"});
        INFO(r.err);
        REQUIRE(r.status == 0);
        CHECK(names_in(out.path()) == std::set<std::string>{"clip.png", "clip.json"});
        CHECK(quartic::test::read_file(out / "clip.json").find("clip.gif") == std::string::npos);
    }
    {
        TempDir out;
        const auto r = run({"run", yaml.string(), "-o", out.path().string()});
        INFO(r.err);
        REQUIRE(r.status == 0);
        CHECK(names_in(out.path()) ==
              std::set<std::string>{"clip.png", "clip.pdf", "clip.json", "clip.gif"});
    }
}

TEST_CASE("run --format svg,png: NAME.svg beside the PNG, the same bytes twice",
          "[run][format][3d]") {
    TempDir in, a, b;
    const fs::path yaml = clip_file(in, "");
    for (const TempDir* out : {&a, &b}) {
        const auto r =
            run({"run", yaml.string(), "-o", out->path().string(), "--format", "svg,png"});
        INFO(r.err);
        REQUIRE(r.status == 0);
    }
    CHECK(names_in(a.path()) == std::set<std::string>{"clip.svg", "clip.png", "clip.json"});
    const std::string svg = quartic::test::read_file(a / "clip.svg");
    CHECK(svg.starts_with("<?xml"));
    CHECK(svg == quartic::test::read_file(b / "clip.svg"));
}

TEST_CASE("run --format: bad lists exit 2 naming --format, and nothing is written",
          "[run][format][3d]") {
    TempDir in;
    const fs::path good = clip_file(in, "");
    const fs::path odd = clip_file(in, "", 161, "odd");
    struct Case {
        std::string file, format, phrase;
    };
    const Case cases[] = {
        {good, "tiff", "expected a comma-separated list of png, pdf, svg, gif and mp4"},
        {good, "png,,pdf", "an empty item"},
        {good, "gif,gif", "'gif' twice"},
        {good, "", "an empty item"},
        {odd, "mp4", "mp4 needs even animation sides"},
        {QUARTIC_FIGURES "/figS1-wick.yaml", "png,gif", "expected an experiment that animates"},
    };
    for (const Case& c : cases) {
        TempDir out;
        const auto r = run({"run", c.file, "-o", out / "o", "--format", c.format});
        INFO(c.format << " " << c.file << ": " << r.err);
        CHECK(r.status == 2);
        CHECK(r.err.find("--format: ") != std::string::npos);
        CHECK(r.err.find(c.phrase) != std::string::npos);
        CHECK(!fs::exists(out / "o"));
    }
    // odd sides are fine for a GIF
    TempDir out;
    CHECK(run({"run", odd.string(), "-o", out.path().string(), "--format", "gif"}).status == 0);
}

TEST_CASE("run: an animation the run writes is never also the report", "[run][format]") {
    TempDir in, out;
    const fs::path yaml = clip_file(in, "animation: [gif]\n");
    const auto r =
        run({"run", yaml.string(), "-o", out.path().string(), "--paper", out / "clip.gif"});
    INFO(r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find("written by the same run") != std::string::npos);
    CHECK(fs::is_empty(out.path()));
}

TEST_CASE("run: a progress bar on a terminal's stderr only, and never with --quiet",
          "[run][format][progress][3d]") {
    if (std::system("script --version > /dev/null 2>&1") != 0) {
        WARN("script (util-linux) is not installed: the terminal checks are skipped");
        return;
    }
    // attitude-flip.yaml's 120-frame GIF takes over a second on any machine we know.
    const std::string flip = QUARTIC_FIGURES "/attitude-flip.yaml";
    auto on_terminal = [&](const std::string& extra) {
        TempDir out;
        // script(1) gives the command a pseudo-terminal; its own output goes to stdout.
        return quartic::test::run_command("script -qec \"'" QUARTIC_REPORT_BIN "' run '" + flip +
                                          "' -o '" + out.path().string() + "' --format gif " +
                                          extra + "\" /dev/null");
    };
    const auto shown = on_terminal("");
    INFO(shown.output);
    CHECK(shown.exit_code == 0);
    CHECK(shown.output.find("quartic-report run: [") != std::string::npos);
    CHECK(shown.output.find("/120 frames") != std::string::npos);
    CHECK(shown.output.find("\r\033[K") != std::string::npos);  // cleared before the next line
    const auto quiet = on_terminal("--quiet");
    CHECK(quiet.exit_code == 0);
    CHECK(quiet.output.find("quartic-report run: [") == std::string::npos);
    // stderr a pipe: the progress lines only, no control characters
    TempDir out;
    const auto piped = run({"run", flip, "-o", out.path().string(), "--format", "gif"});
    CHECK(piped.status == 0);
    CHECK(piped.err.find('\r') == std::string::npos);
    CHECK(piped.err.find("rendered ") != std::string::npos);
}
