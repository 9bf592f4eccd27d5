// SPDX-License-Identifier: BSD-3-Clause
// Rendering through the GL module in this process.
#include "helpers.hpp"
#include "sample_scene.hpp"

#include "render3d/detail/frame.hpp"
#include "render3d/error.hpp"
#include "render3d/renderer.hpp"
#include "render3d/shapes.hpp"
#include "render3d/transform.hpp"

#include <catch2/catch.hpp>

#include <thread>
#include <vector>

using namespace quartic::render3d;
using render3d_test::ink_centroid;

namespace {

using Pixel = std::array<std::uint8_t, 4>;

Scene single(Mesh mesh, Vec3 at, Rgba color, Rgba background) {
    Scene s;
    s.background = background;
    s.camera.eye = {3, -4, 2.5};
    s.camera.target = at;
    s.camera.up = {0, 0, 1};
    s.add(std::move(mesh), translation(at), {color});
    return s;
}

// A matte blue box seen face-on from +z through an orthographic lens ortho_height tall.
Scene face_on(Mesh mesh, const Mat4& place, double ortho_height, Rgba background) {
    Scene s;
    s.background = background;
    s.camera.eye = {0, 0, 5};
    s.camera.projection = Projection::orthographic;
    s.camera.ortho_height = ortho_height;
    s.add(std::move(mesh), place, {rgba(0x1f77b4), 0, 32});
    return s;
}

}  // namespace

TEST_CASE("the module reports llvmpipe with OpenGL 3.3 core or later", "[render3d][gl]") {
    std::string text = renderer_description();
    INFO(text);
    REQUIRE(text.find("llvmpipe") != std::string::npos);
    REQUIRE(text.find("Core Profile") != std::string::npos);
    REQUIRE(module_path() == RENDER3D_MODULE);
}

TEST_CASE("a box has ink at its projected centre and background in the corners", "[render3d][gl]") {
    Rgba bg{1, 1, 1, 1};
    Scene s = single(box({1, 1, 1}), {0.5, 0.2, 0}, rgba(0x1f77b4), bg);
    Image image = render(s, {160, 120, 4});
    REQUIRE(image.width == 160);
    REQUIRE(image.height == 120);
    REQUIRE(image.rgba.size() == 160 * 120 * 4);
    ImagePoint c = project(s.camera, 160, 120, {0.5, 0.2, 0});
    Pixel centre = image.pixel(int(c.x), int(c.y));
    REQUIRE(centre[3] == 255);
    REQUIRE(centre[2] > centre[0]);  // blue, lit
    REQUIRE(centre != Pixel{255, 255, 255, 255});
    for (auto [x, y] : {std::pair{0, 0}, {159, 0}, {0, 119}, {159, 119}})
        REQUIRE(image.pixel(x, y) == Pixel{255, 255, 255, 255});
}

TEST_CASE("a transparent background stays transparent, ink is straight alpha", "[render3d][gl]") {
    Scene s = single(sphere(0.8), {0, 0, 0}, {1, 0, 0, 1}, transparent);
    Image image = render(s, {100, 100, 4});
    REQUIRE(image.pixel(0, 0) == Pixel{0, 0, 0, 0});
    Pixel centre = image.pixel(50, 50);
    REQUIRE(centre[3] == 255);
    REQUIRE(centre[0] > 100);
    REQUIRE(centre[1] == centre[2]);  // pure red material: no green or blue but specular
    // Multisampling gives partly covered edge pixels; straight alpha keeps their red
    // full rather than darkened towards the transparent black around.
    auto partial_pixels = [](const Image& im) {
        int n = 0;
        for (int y = 0; y < im.height; ++y)
            for (int x = 0; x < im.width; ++x) {
                Pixel p = im.pixel(x, y);
                if (p[3] > 0 && p[3] < 255) {
                    ++n;
                    REQUIRE(p[0] > 60);
                }
            }
        return n;
    };
    REQUIRE(partial_pixels(image) > 50);
    REQUIRE(partial_pixels(render(s, {100, 100, 1})) == 0);
}

TEST_CASE("a small sphere's ink is centred on its projection", "[render3d][gl]") {
    for (Vec3 at : {Vec3{0.8, 0.4, -0.3}, Vec3{-1.1, 0.2, 0.6}, Vec3{0.3, -0.9, 0.9}}) {
        for (Projection lens : {Projection::perspective, Projection::orthographic}) {
            Scene s;
            s.camera.eye = {2, -6, 3};
            s.camera.up = {0, 0, 1};
            s.camera.projection = lens;
            s.camera.ortho_height = 3;
            s.add(sphere(0.08, 24, 12), translation(at), {rgba(0x808080)});
            Image image = render(s, {240, 180, 4});
            auto ink = ink_centroid(image);
            ImagePoint p = project(s.camera, 240, 180, at);
            CAPTURE(at.x, at.y, at.z, int(lens), ink.x, ink.y, p.x, p.y);
            REQUIRE(ink.weight > 0);
            REQUIRE(std::abs(ink.x - p.x) < 1.0);
            REQUIRE(std::abs(ink.y - p.y) < 1.0);
        }
    }
}

TEST_CASE("the nearer of two boxes hides the farther one", "[render3d][gl]") {
    Scene s;
    s.camera.eye = {0, 0, 10};
    s.add(box({2, 2, 0.2}), translation({0, 0, -1}), {{0, 1, 0, 1}, 0});
    s.add(box({1, 1, 0.2}), translation({0, 0, 1}), {{1, 0, 0, 1}, 0});
    Image image = render(s, {64, 64, 4});
    Pixel centre = image.pixel(32, 32);
    REQUIRE(centre[0] > 0);
    REQUIRE(centre[1] == 0);
    // Translucent: the farther one shows through.
    s.objects[1].material.color.a = 0.5;
    Pixel mixed = render(s, {64, 64, 4}).pixel(32, 32);
    REQUIRE(mixed[0] > 0);
    REQUIRE(mixed[1] > 0);
    REQUIRE(mixed[3] == 255);
}

TEST_CASE("back faces: culled for closed meshes, lit from behind for open ones", "[render3d][gl]") {
    // One triangle facing away from the camera (its front is -z, the camera at +z).
    Mesh tri;
    tri.add_vertex({-1, -1, 0}, {0, 0, -1});
    tri.add_vertex({0, 1, 0}, {0, 0, -1});
    tri.add_vertex({1, -1, 0}, {0, 0, -1});
    tri.add_triangle(0, 1, 2);
    Scene s;
    s.camera.eye = {0, 0, 4};
    s.add(tri);
    REQUIRE(render(s, {32, 32, 4}).pixel(16, 18)[3] == 255);
    tri.closed = true;
    s.objects.clear();
    s.add(tri);
    REQUIRE(render(s, {32, 32, 4}).pixel(16, 18)[3] == 0);
}

TEST_CASE("a mirroring transform draws a symmetric box unchanged", "[render3d][gl]") {
    Scene plain = single(box({1, 1, 1}), {0, 0, 0}, rgba(0x2ca02c), transparent);
    Scene mirrored = plain;
    mirrored.objects[0].transform = scaling(Vec3{-1, 1, 1});
    REQUIRE(render(mirrored, {64, 64, 4}).rgba == render(plain, {64, 64, 4}).rgba);
}

TEST_CASE("resolving part of the image changes no pixel of it", "[render3d][gl]") {
    // Alone, the sphere's region is small; a speck in a corner widens it to the image.
    Scene alone;
    alone.camera.eye = {0, 0, 6};
    alone.background = {0.9, 0.8, 0.7, 1};
    alone.add(sphere(0.7), {}, {rgba(0x9467bd)});
    Scene wide = alone;
    wide.add(sphere(0.01), translation({-2, 1.5, 0}), {rgba(0x000000)});
    for (int n : {2, 4}) {
        Image a = render(alone, {200, 150, n}), b = render(wide, {200, 150, n});
        ImagePoint speck = project(wide.camera, 200, 150, {-2, 1.5, 0});
        int differing = 0;
        for (int y = 0; y < 150; ++y)
            for (int x = 0; x < 200; ++x)
                if (a.pixel(x, y) != b.pixel(x, y)) {
                    ++differing;
                    INFO(n << " samples, pixel " << x << ", " << y);
                    REQUIRE(std::abs(x + 0.5 - speck.x) < 3);
                    REQUIRE(std::abs(y + 0.5 - speck.y) < 3);
                }
        REQUIRE(differing > 0);
    }
}

// A matte square seen face-on through an orthographic lens has one colour inside; a pixel
// its slanted edge crosses covers k of its n samples, so its resolved bytes are the mean
// k/n of the square's and (n - k)/n of the background's, to half a level. Four samples are
// llvmpipe's multisampling; two are two passes at 1x, averaged.
TEST_CASE("an edge pixel is the mean of its samples", "[render3d][gl]") {
    const Scene s = face_on(box({1.6, 1.6, 0.2}), rotation({0, 0, 1}, 0.3), 3, {1, 1, 1, 1});
    for (int n : {1, 2, 4}) {
        Image image = render(s, {120, 120, n});
        const Pixel inside = image.pixel(60, 60), outside = image.pixel(0, 0);
        REQUIRE(outside == Pixel{255, 255, 255, 255});
        // Whether p is, channel by channel, k/n of inside and (n - k)/n of outside.
        auto mean_of = [&](const Pixel& p, int k) {
            for (int c = 0; c < 3; ++c)
                if (std::abs(p[c] - (k * inside[c] + (n - k) * outside[c]) / double(n)) > 0.5)
                    return false;
            return true;
        };
        int blended = 0;
        for (int y = 0; y < 120; ++y)
            for (int x = 0; x < 120; ++x) {
                const Pixel p = image.pixel(x, y);
                if (p == inside || p == outside) continue;
                INFO(n << " samples, pixel " << x << ", " << y);
                bool some_k = false;
                for (int k = 1; k < n; ++k) some_k = some_k || mean_of(p, k);
                REQUIRE(some_k);
                REQUIRE(p[3] == 255);
                ++blended;
            }
        if (n > 1) REQUIRE(blended > 100);  // the four edges, about 170 pixels
        if (n == 1) REQUIRE(blended == 0);
    }
}

// 40 pixels a unit: a square of half side 10.3 / 40 about the centre has its edges 0.3
// pixel into pixels 70 and 49 (right, top; left, bottom: 49.7). Two samples at (-1/4,
// -1/4) and (+1/4, +1/4) from a pixel's centre see one inside and one outside there, so
// those pixels are the half-and-half mean; an offset of 0 or 1/2 would fill or empty them.
TEST_CASE("two samples sit a quarter pixel either way of the centre, on the diagonal",
          "[render3d][gl]") {
    const double side = 2 * 10.3 / 40;
    const Scene s = face_on(box({side, side, 0.2}), {}, 3, {1, 1, 1, 1});
    const Image image = render(s, {120, 120, 2});
    const Pixel inside = image.pixel(60, 60), outside = image.pixel(0, 0);
    REQUIRE(inside != outside);
    auto half_and_half = [&](int x, int y) {
        const Pixel p = image.pixel(x, y);
        INFO("pixel " << x << ", " << y);
        for (int c = 0; c < 4; ++c) REQUIRE(std::abs(p[c] - (inside[c] + outside[c]) / 2.0) <= 0.5);
    };
    for (int along : {52, 60, 67}) {
        half_and_half(70, along);  // right edge
        half_and_half(49, along);  // left edge
        half_and_half(along, 70);  // top or bottom edge
        half_and_half(along, 49);
        REQUIRE(image.pixel(69, along) == inside);
        REQUIRE(image.pixel(71, along) == outside);
        REQUIRE(image.pixel(50, along) == inside);
        REQUIRE(image.pixel(48, along) == outside);
    }
    // The corners, with y upwards (pixel() counts rows from the top: row 119 - y): at
    // (70, 70) the sample (70.25, 70.25) is in, (70.75, 70.75) out; at (70, 49) both
    // (70.25, 49.25) and (70.75, 49.75) are out.
    half_and_half(70, 119 - 70);
    half_and_half(49, 119 - 49);
    REQUIRE(image.pixel(70, 119 - 49) == outside);
    REQUIRE(image.pixel(49, 119 - 70) == outside);
}

// Two passes side by side need twice the region's width; past the driver's limit (16384
// in llvmpipe) two samples are the driver's multisampling, which gives four.
TEST_CASE("two samples too wide for two passes are the driver's multisampling", "[render3d][gl]") {
    // A long bar across the whole strip, its slightly slanted edges crossing it.
    const Scene s = face_on(box({100, 0.006, 0.2}), rotation({0, 0, 1}, 0.0004), 0.01, transparent);
    const Image wide = render(s, {9000, 8, 2});
    int partly = 0;
    for (int x = 0; x < 9000; ++x)
        for (int y = 0; y < 8; ++y) partly += wide.pixel(x, y)[3] % 255 != 0;
    REQUIRE(partly > 100);
    REQUIRE(wide.rgba == render(s, {9000, 8, 4}).rgba);
    REQUIRE(wide.rgba != render(s, {9000, 8, 1}).rgba);
}

TEST_CASE("the same scene gives the same bytes twice, on other threads too", "[render3d][gl]") {
    Scene s = render3d_test::sample_scene();
    Image a = render(s, {320, 240, 4});
    Image b = render(s, {320, 240, 4});
    REQUIRE(a.rgba == b.rgba);
    Image other_size = render(s, {100, 80, 1});  // reallocates the targets
    REQUIRE(render(s, {320, 240, 4}).rgba == a.rgba);
    const Image two = render(s, {320, 240, 2});  // two passes side by side, and back
    REQUIRE(two.rgba != a.rgba);
    REQUIRE(render(s, {320, 240, 4}).rgba == a.rgba);
    REQUIRE(render(s, {320, 240, 2}).rgba == two.rgba);
    Image c, d;
    std::thread t1([&] { c = render(s, {320, 240, 4}); });
    std::thread t2([&] { d = render(s, {320, 240, 4}); });
    t1.join();
    t2.join();
    REQUIRE(c.rgba == a.rgba);
    REQUIRE(d.rgba == a.rgba);
}

TEST_CASE("render_argb32 is render's picture premultiplied, top row first", "[render3d][gl]") {
    Scene s = render3d_test::sample_scene();
    s.background = {0, 0, 0, 0};  // a translucent sphere, and edges: partial alpha
    for (const int samples : {1, 2, 4}) {
        const RenderOptions o{160, 121, samples};
        const Image straight = render(s, o);
        const std::vector<std::uint32_t> words = render_argb32(s, o);
        REQUIRE(words.size() == 160u * 121u);
        int wrong = 0, partial = 0;
        for (int y = 0; y < o.height; ++y)
            for (int x = 0; x < o.width; ++x) {
                const Pixel p = straight.pixel(x, y);
                const unsigned a = p[3];
                auto pm = [a](unsigned v) { return (v * a + 127) / 255; };
                const std::uint32_t want = a << 24 | pm(p[0]) << 16 | pm(p[1]) << 8 | pm(p[2]);
                wrong += words[std::size_t(y) * o.width + x] != want;
                partial += a % 255 != 0;
            }
        CAPTURE(samples);
        REQUIRE(partial > 100);
        REQUIRE(wrong == 0);
    }
    REQUIRE_THROWS_AS(render_argb32(s, {0, 10, 4}), Error);
}

TEST_CASE("a frame drawn into a kept larger target has the bytes of one drawn alone",
          "[render3d][gl]") {
    // A context keeps its target for regions a little smaller (gl/context.cpp). With two
    // samples the frame is two passes side by side, so the second pass must start where
    // the frame's own region ends, not where the kept target does.
    const Scene s = render3d_test::sample_scene();
    Scene wider = s;  // a small box to the right widens the region by a quarter
    wider.add(box({0.1, 0.1, 0.1}), translation({3, 2, 0.4}), {rgba(0x222222)});
    Scene small;  // the small box alone: a region far smaller, inside the others
    small.camera = s.camera;
    small.add(box({0.1, 0.1, 0.1}), translation({0, 0, 0.3}), {rgba(0x222222)});
    const RenderOptions o{320, 240, 2};
    auto region = [&](const Scene& scene) {
        return detail::covered_region(scene, detail::draw_order(scene), o.width, o.height);
    };
    const auto own = region(s), wide = region(wider);
    REQUIRE((wide[2] + 63) / 64 > (own[2] + 63) / 64);  // another 64-pixel tile wider
    REQUIRE(wide[2] * wide[3] <= 2 * own[2] * own[3]);  // close enough to be kept
    REQUIRE(region(small)[2] * region(small)[3] * 4 < own[2] * own[3]);  // not kept for s
    render(small, o);                                                    // a small target
    const Image alone = render(s, o);                                    // one of s's own size
    render(wider, o);  // a wider one, kept for s next
    REQUIRE(render(s, o).rgba == alone.rgba);
}

TEST_CASE("more threads than contexts draw the same bytes as one", "[render3d][gl]") {
    // The module lends its contexts (one a core) to the threads that render: a context
    // drawn on one thread at one size and sample count draws the next frame on another.
    const Scene s = render3d_test::sample_scene();
    const RenderOptions sizes[3] = {{320, 240, 4}, {200, 150, 2}, {96, 64, 1}};
    std::vector<Image> expected;
    for (const RenderOptions& o : sizes) expected.push_back(render(s, o));
    constexpr int threads = 8, frames = 6;
    std::vector<int> wrong(threads, 0);
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
        pool.emplace_back([&, t] {
            for (int k = 0; k < frames; ++k) {
                const int which = (t + k) % 3;
                wrong[t] += render(s, sizes[which]).rgba != expected[which].rgba;
            }
        });
    for (std::thread& t : pool) t.join();
    for (int t = 0; t < threads; ++t) REQUIRE(wrong[t] == 0);
}

TEST_CASE("render errors are exceptions, not blank images", "[render3d][gl]") {
    Scene s = render3d_test::sample_scene();
    REQUIRE_THROWS_AS(render(s, {10, 10, 16}), Error);
    REQUIRE_THROWS_WITH(render(s, {10, 10, 8}), Catch::Contains("the driver offers at most 4"));
    REQUIRE_THROWS_WITH(render(s, {20000, 10, 4}), Catch::Contains("not in 1..16384"));
    Scene empty;
    for (int n : {1, 2, 4}) {
        Image blank = render(empty, {8, 8, n});  // no objects is a valid, empty picture
        REQUIRE(blank.pixel(4, 4) == Pixel{0, 0, 0, 0});
    }
}
