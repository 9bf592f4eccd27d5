// SPDX-License-Identifier: BSD-3-Clause
// Clipping and decimation against hand-worked geometry.
#include <catch2/catch.hpp>

#include <cmath>

#include "plot/detail/clip.hpp"

using namespace quartic::plot;
using namespace quartic::plot::detail;

TEST_CASE("clip_segment keeps the part inside", "[clip]") {
    const Rect r{0, 0, 10, 10};
    Point a{-5, 5}, b{15, 5};  // horizontal through the box
    REQUIRE(clip_segment(a, b, r));
    CHECK(a.x == 0);
    CHECK(b.x == 10);
    Point c{-5, -5}, d{15, 15};  // the diagonal: enters at (0,0), leaves at (10,10)
    REQUIRE(clip_segment(c, d, r));
    CHECK(c.x == Approx(0));
    CHECK(d.y == Approx(10));
    Point e{-5, 0.5}, f{0.5, -5};  // passes the corner outside the box
    CHECK_FALSE(clip_segment(e, f, r));
    Point g{2, 2}, h{3, 4};  // inside: unchanged
    REQUIRE(clip_segment(g, h, r));
    CHECK((g.x == 2 && h.y == 4));
    // A far-off end point (a potential running off the axes) is brought to the edge.
    Point i{5, 5}, j{5 + 1e-9, 1e300};
    REQUIRE(clip_segment(i, j, r));
    CHECK(j.y == 10);
}

TEST_CASE("clip_polyline splits at the box and at non-finite points", "[clip]") {
    const Rect r{0, 0, 10, 10};
    // In, out across the top, back in: two pieces.
    const std::vector<Point> zig{{1, 5}, {3, -5}, {5, 5}, {6, 6}, {7, NAN}, {8, 5}, {9, 6}};
    const auto pieces = clip_polyline(zig, r);
    REQUIRE(pieces.size() == 3);
    CHECK(pieces[0].size() == 2);  // (1,5) -> (2,0)
    CHECK(pieces[0][1].x == Approx(2));
    CHECK(pieces[0][1].y == Approx(0));
    CHECK(pieces[1].size() == 3);  // (4,0) -> (5,5) -> (6,6)
    CHECK(pieces[1][0].x == Approx(4));
    CHECK(pieces[2].size() == 2);  // (8,5) -> (9,6)
}

TEST_CASE("clip_polygon cuts to the box", "[clip]") {
    // The triangle (0,0) (20,0) (0,20) covers all of [0,10]² (its hypotenuse x + y = 20
    // touches the box only at (10,10)): area 100.
    const std::vector<Point> tri{{0, 0}, {20, 0}, {0, 20}};
    const auto p = clip_polygon(tri, Rect{0, 0, 10, 10});
    double area = 0;  // shoelace
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Point& u = p[i];
        const Point& v = p[(i + 1) % p.size()];
        area += u.x * v.y - v.x * u.y;
    }
    CHECK(std::abs(area) / 2 == Approx(100));
    // The triangle (0,0) (10,0) (0,10) cut to [5,15] x [0,15]: the corner triangle
    // (5,0) (10,0) (5,5), area 12.5.
    const std::vector<Point> small{{0, 0}, {10, 0}, {0, 10}};
    const auto q = clip_polygon(small, Rect{5, 0, 10, 15});
    area = 0;
    for (std::size_t i = 0; i < q.size(); ++i) {
        const Point& u = q[i];
        const Point& v = q[(i + 1) % q.size()];
        area += u.x * v.y - v.x * u.y;
    }
    CHECK(std::abs(area) / 2 == Approx(12.5));
    CHECK(clip_polygon(small, Rect{20, 20, 5, 5}).empty());
}

TEST_CASE("decimate drops only points within the tolerance", "[clip]") {
    // A straight line of 101 points keeps its two ends.
    std::vector<Point> line;
    for (int i = 0; i <= 100; ++i) line.push_back({double(i), 2.0 * i});
    const auto d = decimate(line, 0.1);
    CHECK(d.size() <= 6);  // runs are capped at 24 points
    CHECK(d.front().x == 0);
    CHECK(d.back().x == 100);
    // A circle of radius 100 sampled at 1000 points: every dropped point lies within
    // 0.2 of the kept polyline.
    std::vector<Point> circle;
    for (int i = 0; i < 1000; ++i) {
        const double t = 2 * M_PI * i / 999;
        circle.push_back({100 * std::cos(t), 100 * std::sin(t)});
    }
    const auto c = decimate(circle, 0.2);
    CHECK(c.size() < 200);
    for (const Point& p : circle) {
        double best = 1e9;
        for (std::size_t k = 0; k + 1 < c.size(); ++k) {
            const Point a = c[k], b = c[k + 1];
            const double dx = b.x - a.x, dy = b.y - a.y;
            double t = ((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy);
            t = std::clamp(t, 0.0, 1.0);
            best = std::min(best, std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy));
        }
        CHECK(best <= 0.2 + 1e-12);
    }
}
