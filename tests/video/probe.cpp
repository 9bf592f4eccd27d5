// SPDX-License-Identifier: BSD-3-Clause
// A helper the tests run in child processes; it links quartic_plot and the MP4 loader
// (quartic_video), not libav*: a 2D program that can write MP4s.
//   video_probe mp4       encode the test MP4, print "SIZE HASH" of its bytes
//   video_probe gif       the same for the test GIF
//   video_probe maps      print whether libavcodec is mapped before and after an MP4
//                         (a GIF is encoded first: it must not load libav*)
//   video_probe open      print whether libavcodec is mapped once an MP4 encoder is
//                         made, and once it is opened
//   video_probe module    print the path of the module loaded
// Exit 1 with the exception's message on stderr on failure.
#include "helpers.hpp"

#include <cstdio>
#include <fstream>
#include <string>

namespace {

bool libavcodec_mapped() {
    std::ifstream maps("/proc/self/maps");
    std::string line;
    while (std::getline(maps, line))
        if (line.find("libavcodec") != std::string::npos) return true;
    return false;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string mode = argc > 1 ? argv[1] : "mp4";
    try {
        if (mode == "mp4") {
            std::fputs(video_test::hash_line(video_test::mp4_clip()).c_str(), stdout);
        } else if (mode == "gif") {
            std::fputs(video_test::hash_line(video_test::gif_clip()).c_str(), stdout);
        } else if (mode == "maps") {
            video_test::gif_clip();
            const bool before = libavcodec_mapped();
            video_test::mp4_clip();
            std::printf("before %s after %s\n", before ? "yes" : "no",
                        libavcodec_mapped() ? "yes" : "no");
        } else if (mode == "open") {
            quartic::video::Mp4Encoder mp4(64, 48, 10);
            const bool made = libavcodec_mapped();
            mp4.open();
            std::printf("made %s opened %s\n", made ? "yes" : "no",
                        libavcodec_mapped() ? "yes" : "no");
        } else if (mode == "module") {
            std::printf("%s\n", quartic::video::module_path().c_str());
        } else {
            std::fprintf(stderr, "unknown mode %s\n", mode.c_str());
            return 2;
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
    return 0;
}
