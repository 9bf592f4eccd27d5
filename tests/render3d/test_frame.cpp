// SPDX-License-Identifier: BSD-3-Clause
// The GL-free parts of rendering: validation, draw order, the environment, the loader's
// search path and unpremultiplication.
#include "render3d/detail/frame.hpp"
#include "render3d/detail/module.hpp"
#include "render3d/environment.hpp"
#include "render3d/error.hpp"
#include "render3d/image.hpp"
#include "render3d/shapes.hpp"
#include "render3d/transform.hpp"

#include <catch2/catch.hpp>

#include <cstring>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

using namespace quartic::render3d;

namespace {

Scene three_spheres() {
    Scene s;
    s.camera.eye = {0, 0, 10};
    auto ball = std::make_shared<const Mesh>(sphere(0.5, 8, 4));
    s.add(ball, translation({0, 0, 2}), {rgba(0xff0000, 0.5)});   // nearest
    s.add(ball, translation({0, 0, -3}), {rgba(0x00ff00, 0.5)});  // farthest
    s.add(ball, translation({1, 0, 0}), {rgba(0x0000ff)});        // opaque
    s.add(ball, translation({2, 0, 0}), {rgba(0x0000ff, 0.0)});   // invisible
    return s;
}

// Restores an environment variable at scope exit.
struct SavedEnv {
    std::string name;
    std::optional<std::string> value;
    explicit SavedEnv(std::string n) : name(std::move(n)) {
        if (const char* v = std::getenv(name.c_str())) value = v;
    }
    ~SavedEnv() {
        if (value)
            ::setenv(name.c_str(), value->c_str(), 1);
        else
            ::unsetenv(name.c_str());
    }
};

}  // namespace

TEST_CASE("draw order: opaque first, then translucent far to near", "[render3d][frame]") {
    Scene s = three_spheres();
    REQUIRE(detail::draw_order(s) == std::vector<std::size_t>{2, 1, 0});
    detail::FrameData data = detail::build_frame(s, {64, 32, 4});
    REQUIRE(data.frame.draw_count == 3);
    REQUIRE(data.frame.draws == data.draws.data());
    REQUIRE_FALSE(data.draws[0].translucent);
    REQUIRE(data.draws[1].translucent);
    REQUIRE(data.draws[1].color[1] == 1.0f);
    REQUIRE(data.frame.width == 64);
}

TEST_CASE("covered_region holds the projected boxes, or everything", "[render3d][frame]") {
    Scene s;
    s.camera.eye = {0, 0, 10};
    s.camera.fov_y_degrees = 90;  // at distance 10 the view spans y in [-10, 10]
    s.add(box({2, 2, 2}), translation({5, 0, 0}));
    // Corners at x 4..6, y -1..1, z -1..1 (distances 9..11): window x from
    // (4 / 11 + 1) 50 = 68.2 to (6 / 9 + 1) 50 = 83.3 in a 100 x 100 image.
    std::array<int, 4> r = detail::covered_region(s, {0}, 100, 100);
    REQUIRE(r == std::array<int, 4>{66, 42, 20, 16});
    REQUIRE(detail::covered_region(s, {}, 100, 100) == std::array<int, 4>{0, 0, 0, 0});
    s.add(box({1, 1, 1}), translation({0, 0, 10}));  // around the eye
    REQUIRE(detail::covered_region(s, {0, 1}, 100, 100) == std::array<int, 4>{0, 0, 100, 100});
    s.objects[1].transform = translation({-50, 0, 0});  // far outside the view
    REQUIRE(detail::covered_region(s, {0, 1}, 100, 100) == std::array<int, 4>{0, 42, 86, 16});
}

TEST_CASE("world-space lights are turned into eye space", "[render3d][frame]") {
    Scene s = three_spheres();
    s.camera.eye = {10, 0, 0};
    s.camera.up = {0, 0, 1};
    s.lights = {Light{{1, 0, 0}, {1, 1, 1}, false}, Light{{0, 0, 3}, {1, 1, 1}, true}};
    detail::FrameData data = detail::build_frame(s, {8, 8, 1});
    // A light behind the camera shines along the view: eye-space +z.
    REQUIRE(data.frame.lights[0].direction[2] == Approx(1.0f));
    REQUIRE(data.frame.lights[1].direction[2] == Approx(1.0f));
    REQUIRE(data.frame.light_count == 2);
}

TEST_CASE("build_frame names what is wrong", "[render3d][frame]") {
    Scene s = three_spheres();
    REQUIRE_THROWS_WITH(detail::build_frame(s, {0, 10, 4}), Catch::Contains("image size 0x10"));
    REQUIRE_THROWS_WITH(detail::build_frame(s, {10, 10, 3}), Catch::Contains("samples 3"));
    Scene bad = s;
    bad.objects[1].mesh = nullptr;
    REQUIRE_THROWS_WITH(detail::build_frame(bad, {}), Catch::Contains("object 1: no mesh"));
    bad = s;
    bad.objects[0].transform.m[5] = std::nan("");
    REQUIRE_THROWS_WITH(detail::build_frame(bad, {}), Catch::Contains("object 0: non-finite"));
    bad = s;
    bad.objects[2].transform = scaling(0.0);
    REQUIRE_THROWS_WITH(detail::build_frame(bad, {}), Catch::Contains("object 2: singular"));
    bad = s;
    bad.objects[0].material.color.r = 2;
    REQUIRE_THROWS_WITH(detail::build_frame(bad, {}), Catch::Contains("colour channels"));
    bad = s;
    bad.lights.resize(5);
    REQUIRE_THROWS_WITH(detail::build_frame(bad, {}), Catch::Contains("5 lights"));
    bad = s;
    bad.objects[0].mesh = std::make_shared<const Mesh>();
    REQUIRE_THROWS_WITH(detail::build_frame(bad, {}), Catch::Contains("empty mesh"));
}

TEST_CASE("unpremultiply restores straight alpha exactly", "[render3d][frame]") {
    std::uint8_t px[] = {128, 64, 0, 128, 10, 20, 30, 255, 5, 5, 5, 0, 1, 0, 0, 2};
    unpremultiply(px, 4);
    REQUIRE(std::vector<int>(px, px + 16) ==
            std::vector<int>{255, 128, 0, 128, 10, 20, 30, 255, 0, 0, 0, 0, 128, 0, 0, 2});
}

TEST_CASE("rgba_to_argb32_rows is unpremultiply premultiplied again, rows flipped",
          "[render3d][frame]") {
    // Every (c, a), c in both orders of the channels, rows of odd and even counts: the
    // words must be those of unpremultiply followed by round(s a / 255), the premultiply
    // of plot::raster_from_gl_rgba, with the bottom row first.
    for (const int height : {1, 2, 3}) {
        const int width = 256 * 256 / height + 1;
        std::vector<std::uint8_t> rgba;
        for (int i = 0; i < width * height; ++i) {
            const auto c = std::uint8_t(i % 256), a = std::uint8_t(i / 256 % 256);
            rgba.insert(rgba.end(), {c, std::uint8_t(255 - c), std::uint8_t(c / 2), a});
        }
        std::vector<std::uint8_t> straight = rgba;
        unpremultiply(straight.data(), straight.size() / 4);
        std::vector<std::uint32_t> words(rgba.size() / 4);
        std::memcpy(words.data(), rgba.data(), rgba.size());
        rgba_to_argb32_rows(words.data(), width, height);
        int wrong = 0;
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) {
                const std::uint8_t* s = &straight[4 * (std::size_t(height - 1 - y) * width + x)];
                const unsigned a = s[3];
                auto pm = [a](unsigned v) { return (v * a + 127) / 255; };
                const std::uint32_t want = a << 24 | pm(s[0]) << 16 | pm(s[1]) << 8 | pm(s[2]);
                wrong += words[std::size_t(y) * width + x] != want;
            }
        CAPTURE(height);
        REQUIRE(wrong == 0);
    }
}

TEST_CASE("GALLIUM_DRIVER: values other than llvmpipe become llvmpipe, unset stays unset",
          "[render3d][frame]") {
    SavedEnv saved("GALLIUM_DRIVER");
    ::setenv("GALLIUM_DRIVER", "no-such-driver", 1);
    REQUIRE(sanitize_gallium_driver() == std::optional<std::string>("no-such-driver"));
    REQUIRE(std::string(std::getenv("GALLIUM_DRIVER")) == "llvmpipe");
    // softpipe cannot multisample: every 3D panel would fail.
    ::setenv("GALLIUM_DRIVER", "softpipe", 1);
    REQUIRE(sanitize_gallium_driver() == std::optional<std::string>("softpipe"));
    REQUIRE(std::string(std::getenv("GALLIUM_DRIVER")) == "llvmpipe");
    REQUIRE_FALSE(sanitize_gallium_driver());
    ::unsetenv("GALLIUM_DRIVER");
    REQUIRE_FALSE(sanitize_gallium_driver());
    REQUIRE(std::getenv("GALLIUM_DRIVER") == nullptr);
}

TEST_CASE("sanitize_environment removes Mesa's variables but the thread count",
          "[render3d][frame]") {
    const std::vector<std::string> names = {"MESA_GLSL_VERSION_OVERRIDE",
                                            "MESA_GL_VERSION_OVERRIDE",
                                            "MESA_EXTENSION_OVERRIDE",
                                            "LP_NATIVE_VECTOR_WIDTH",
                                            "DRAW_USE_LLVM",
                                            "GALLIUM_DDEBUG",
                                            "GALLIUM_TRACE",
                                            "ST_DEBUG",
                                            "LP_NUM_THREADS",
                                            "GALLIUM_DRIVER",
                                            "STACK_SIZE"};
    std::vector<SavedEnv> saved(names.begin(), names.end());
    for (const std::string& name : names) ::setenv(name.c_str(), "120", 1);
    std::vector<std::string> expected = {"DRAW_USE_LLVM",
                                         "GALLIUM_DDEBUG",
                                         "GALLIUM_DRIVER",
                                         "GALLIUM_TRACE",
                                         "LP_NATIVE_VECTOR_WIDTH",
                                         "MESA_EXTENSION_OVERRIDE",
                                         "MESA_GLSL_VERSION_OVERRIDE",
                                         "MESA_GL_VERSION_OVERRIDE",
                                         "ST_DEBUG"};
    REQUIRE(sanitize_environment() == expected);
    for (const std::string& name : expected)
        if (name != "GALLIUM_DRIVER") REQUIRE(std::getenv(name.c_str()) == nullptr);
    REQUIRE(std::string(std::getenv("GALLIUM_DRIVER")) == "llvmpipe");
    REQUIRE(std::string(std::getenv("LP_NUM_THREADS")) == "120");
    REQUIRE(std::string(std::getenv("STACK_SIZE")) == "120");  // not Mesa's
    REQUIRE(sanitize_environment().empty());
}

TEST_CASE("module search: the override alone, else the installed place, then the build's",
          "[render3d][frame]") {
    namespace fs = std::filesystem;
    SavedEnv saved(detail::module_env_var);
    ::setenv(detail::module_env_var, "/somewhere/mine.so", 1);
    REQUIRE(detail::module_candidates() == std::vector<std::string>{"/somewhere/mine.so"});
    ::unsetenv(detail::module_env_var);
    std::vector<std::string> paths = detail::module_candidates();
    // This program lies in the build tree: where `install` would put the module relative to
    // it, then the build's own copy.
    const fs::path installed = fs::path(INSTALL_MODULEDIR).lexically_relative(INSTALL_BINDIR);
    const fs::path here = fs::read_symlink("/proc/self/exe").parent_path();
    REQUIRE(paths.size() == (*RENDER3D_MODULE != '\0' ? 2 : 1));
    REQUIRE(paths[0] == (here / installed / "quartic_render3d_gl.so").lexically_normal());
    if (paths.size() == 2) REQUIRE(paths[1] == RENDER3D_MODULE);
}
