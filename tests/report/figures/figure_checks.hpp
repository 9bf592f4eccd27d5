// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Helpers of the figure-builder tests: loading the paper's experiment files, writing
// small experiment files, finding artists in a panel, and looking at the pixels of a
// rendered figure.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "plot/figure.hpp"
#include "plot/layout.hpp"
#include "plot/render.hpp"
#include "plot/style.hpp"
#include "report/experiment.hpp"
#include "report/figures/builders.hpp"
#include "../support.hpp"

namespace quartic::report::test {

// The experiment files of the paper's figures (figures/ in the repository).
inline Experiment paper_experiment(const std::string& name) {
    return load_experiment(std::filesystem::path(QUARTIC_TEMPLATES) / ".." / "figures" /
                           (name + ".yaml"));
}

// An experiment from YAML text, written to a file of that name in `dir`.
inline Experiment experiment_from_text(const TempDir& dir, const std::string& name,
                                       const std::string& yaml) {
    const auto file = dir.path() / (name + ".yaml");
    std::ofstream(file) << yaml;
    return load_experiment(file);
}

// An experiment and what its builder made of it, in the paper style.
struct Built {
    Experiment e;
    BuiltFigure b;
};
inline Built build(Experiment e) {
    const plot::Style style;
    BuiltFigure b = build_figure(e, style);
    return {std::move(e), std::move(b)};
}

inline const std::string minus = "\u2212";  // U+2212, as the figures print it

// f(panel, case, index) for every case of a validation or separatrix figure, with the
// panel's title in the failure messages.
template <class Spec, class F>
void for_each_case(const BuiltFigure& b, const Spec& spec, F f) {
    for (std::size_t i = 0; i < spec.cases.size(); ++i) {
        const plot::Axes& ax = b.figure.panels.at(i);
        INFO(ax.title);
        f(ax, spec.cases[i], i);
    }
}

template <class A>
std::vector<const A*> artists_of(const plot::Axes& ax) {
    std::vector<const A*> out;
    for (const auto& a : ax.artists)
        if (const auto* p = std::get_if<A>(&a)) out.push_back(p);
    return out;
}

// The artists of type A of a panel that show `role` (plot::Line::role and its kin).
template <class A>
std::vector<const A*> artists_with_role(const plot::Axes& ax, std::string_view role) {
    std::vector<const A*> out;
    for (const A* a : artists_of<A>(ax))
        if (a->role == role) out.push_back(a);
    return out;
}

// The Line artist of a panel with that legend label (nullptr if none).
inline const plot::Line* line_labelled(const plot::Axes& ax, const std::string& label) {
    for (const auto* l : artists_of<plot::Line>(ax))
        if (l->label == label) return l;
    return nullptr;
}

// Width and height from a PNG's IHDR chunk (bytes 16..23, big-endian).
inline std::pair<std::uint32_t, std::uint32_t> png_size(const std::string& png) {
    auto be32 = [&](std::size_t at) {
        std::uint32_t v = 0;
        for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | std::uint8_t(png.at(at + i));
        return v;
    };
    return {be32(16), be32(20)};
}

// Pixels of panel p (inside its axes box, 2 px in from the frame) within `tolerance`
// (sum of channel differences) of the colour c as drawn over a white background at
// opacity `alpha`.
inline long count_colour(const plot::Raster& r, const plot::PixelBox& box, plot::Color c,
                         double alpha = 1, int tolerance = 60) {
    const auto channel = [alpha](double v) {
        return int(std::lround(255 * (alpha * v + (1 - alpha))));
    };
    const int R = channel(c.r), G = channel(c.g), B = channel(c.b);
    long n = 0;
    for (int y = box.y + 2; y < box.y + box.height - 2; ++y)
        for (int x = box.x + 2; x < box.x + box.width - 2; ++x) {
            const std::uint32_t p = r.at(x, y);
            const int d = std::abs(int((p >> 16) & 0xff) - R) + std::abs(int((p >> 8) & 0xff) - G) +
                          std::abs(int(p & 0xff) - B);
            if (d <= tolerance) ++n;
        }
    return n;
}

// Renders the figure as the report does (PNG at the experiment's size and dpi) and
// checks the pixel size; returns the raster for looking at the panels.
inline plot::Raster rasterize_checked(const Experiment& e, const plot::Figure& fig) {
    const std::string png = plot::render_png_bytes(fig);
    const auto [w, h] = png_size(png);
    CHECK(w == std::lround(e.figure.width_in * e.figure.dpi));
    CHECK(h == std::lround(e.figure.height_in * e.figure.dpi));
    plot::Raster r = plot::render_raster(fig);
    CHECK(r.width == int(w));
    CHECK(r.height == int(h));
    return r;
}

// Every visible panel shows at least `min_pixels` pixels of colour c.
inline void check_ink(const plot::Figure& fig, const plot::Raster& r, plot::Color c,
                      long min_pixels) {
    const plot::FigureLayout layout = plot::compute_layout(fig);
    for (std::size_t p = 0; p < fig.panels.size(); ++p) {
        if (!fig.panels[p].visible) continue;
        INFO("panel " << p << ": " << fig.panels[p].title);
        CHECK(count_colour(r, plot::pixel_box(layout, p), c) >= min_pixels);
    }
}

}  // namespace quartic::report::test
