// SPDX-License-Identifier: BSD-3-Clause
// A helper the tests run in child processes.
//   render3d_probe hash          render the sample scene, print "WxH HASH"
//   render3d_probe time N [S]    800x600 4x MSAA: ms a frame after warm-up, over N frames
//                                of scene S (sample or handle)
//   render3d_probe module        print the path of the module loaded
//   render3d_probe maps          print whether libOSMesa is mapped before and after a render
// The environment is sanitized first (render3d/environment.hpp). Exit 1 with the
// exception's message on stderr on failure.
#include "sample_scene.hpp"

#include "render3d/environment.hpp"
#include "render3d/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <sys/resource.h>

namespace {

using namespace quartic::render3d;

// User + system CPU time of the process (all its threads) in ms.
double cpu_ms() {
    rusage u{};
    ::getrusage(RUSAGE_SELF, &u);
    auto ms = [](timeval t) { return t.tv_sec * 1e3 + t.tv_usec / 1e3; };
    return ms(u.ru_utime) + ms(u.ru_stime);
}

bool osmesa_mapped() {
    std::ifstream maps("/proc/self/maps");
    std::string line;
    while (std::getline(maps, line))
        if (line.find("libOSMesa") != std::string::npos) return true;
    return false;
}

int time_frames(int frames, const std::string& which) {
    Scene scene = which == "handle" ? render3d_test::handle_scene() : render3d_test::sample_scene();
    RenderOptions options{800, 600, 4};
    auto t0 = std::chrono::steady_clock::now();
    render(scene, options);  // loads the module, creates the context, compiles shaders
    double first =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    for (int i = 0; i < 5; ++i) render(scene, options);  // warm-up
    std::vector<double> ms;
    double cpu0 = cpu_ms();
    for (int i = 0; i < frames; ++i) {
        auto t0 = std::chrono::steady_clock::now();
        render(scene, options);
        ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count());
    }
    double cpu = (cpu_ms() - cpu0) / frames;
    std::sort(ms.begin(), ms.end());
    double sum = 0;
    for (double v : ms) sum += v;
    std::printf(
        "%s scene, 800x600 4x MSAA, %d frames: wall mean %.2f ms, median %.2f ms, min %.2f ms; "
        "CPU (all threads) %.2f ms a frame\n",
        which.c_str(), frames, sum / frames, ms[ms.size() / 2], ms.front(), cpu);
    std::printf("first frame (module load, context, shaders) %.1f ms\n", first);
    std::printf("renderer: %s\n", renderer_description().c_str());
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    sanitize_environment();  // as the program's main does, before any thread
    std::string mode = argc > 1 ? argv[1] : "hash";
    try {
        if (mode == "hash") {
            Image image = render(render3d_test::sample_scene(), {320, 240, 4});
            std::printf("%dx%d %016" PRIx64 "\n", image.width, image.height,
                        render3d_test::image_hash(image));
        } else if (mode == "time") {
            return time_frames(argc > 2 ? std::atoi(argv[2]) : 50, argc > 3 ? argv[3] : "sample");
        } else if (mode == "module") {
            std::printf("%s\n", module_path().c_str());
        } else if (mode == "maps") {
            bool before = osmesa_mapped();
            render(render3d_test::sample_scene(), {64, 48, 4});
            std::printf("before %s after %s\n", before ? "yes" : "no",
                        osmesa_mapped() ? "yes" : "no");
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
