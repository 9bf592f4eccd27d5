// SPDX-License-Identifier: BSD-3-Clause
#include "demo_figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "plot/markup.hpp"

namespace quartic::plot::demo {
namespace {

std::vector<double> linspace(double a, double b, int n) {
    std::vector<double> v(n);
    for (int i = 0; i < n; ++i) v[i] = a + (b - a) * i / (n - 1);
    return v;
}

template <class F>
std::vector<double> map(const std::vector<double>& x, F f) {
    std::vector<double> y;
    for (double v : x) y.push_back(f(v));
    return y;
}

Raster gradient(int w, int h) {
    Raster r(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) r.at(x, y) = argb32(40 + 200 * x / w, 80, 40 + 200 * y / h);
    return r;
}

// A lit orange ball on a transparent ground, as an OpenGL read-back would give it:
// bottom-up straight-alpha RGBA bytes, at whatever size the renderer asks for.
Raster ball(int w, int h) {
    std::vector<std::uint8_t> rgba(4 * std::size_t(w) * std::size_t(h));
    const double r = 0.8 * std::min(w, h) / 2;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double u = (x + 0.5 - w / 2.0) / r, v = (y + 0.5 - h / 2.0) / r;  // v up
            const double zz = 1 - u * u - v * v;
            if (zz <= 0) continue;
            const double lit =
                std::clamp(0.2 + 0.8 * (-0.4 * u + 0.5 * v + 0.77 * std::sqrt(zz)), 0.0, 1.0);
            std::uint8_t* p = &rgba[4 * (std::size_t(y) * w + x)];
            p[0] = std::uint8_t(224 * lit);
            p[1] = std::uint8_t(138 * lit);
            p[2] = 0;
            p[3] = 255;
        }
    return raster_from_gl_rgba(rgba, w, h);
}

std::string fmt_title(const char* s, const char* g) {
    return std::string("(") + s + ", " + g + ")";
}

}  // namespace

Figure grid_3x3() {
    Figure fig(3, 3, 10, 6);
    fig.suptitle = "Spectral taxonomy: the nine archetypes (<i>σ</i>, <i>γ</i>)";
    const auto q = linspace(-1.6, 1.6, 321);
    const std::string m = minus_sign;
    const char* names[3] = {"+1", "0", "\u22121"};
    const double signs[3] = {1, 0, -1};
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
            Axes& ax = fig.panel(r, c);
            const double s = signs[r], g = signs[c];
            ax.title = fmt_title(names[r], names[c]);
            const auto V = map(q, [&](double x) { return s * x * x * x * x / 2 + g * x * x; });
            ax.y.min = -0.6;
            ax.y.max = 0.8;
            ax.x.min = -1.6;
            ax.x.max = 1.6;
            if ((s > 0 && g >= 0) || (s > 0 && g < 0) || (s == 0 && g > 0) || (s < 0 && g > 0)) {
                auto& area = ax.area(q, V, 0.8);
                area.label = "bound region";
                area.color = rgb(0x2a9d3b);
            }
            ax.line(q, V, "<i>V</i>(<i>q</i>)").color = rgb(0x0b5fa5);
            ax.hline(0);
            if (r == 2) ax.x.label = "<i>q</i>";
            if (c == 0)
                ax.y.label = "<i>V</i>(<i>q</i>) = <i>σq</i>" + sup("4", 10) + "/2 + <i>γq</i>" +
                             sup("2", 10);
        }
    }
    // Extra content in a few panels.
    Axes& rings = fig.panel(1, 1);
    rings.artists.clear();
    rings.title = "Spectral weights, <i>Ω</i>" + sub("0", 11) + " = " + "√2";
    rings.y = Axis{};
    rings.x = Axis{};
    rings.y.scale = Scale::log;
    rings.y.min = 1e-6;
    rings.y.max = 10;
    rings.x.label = "<i>n</i><i>Ω</i>₀";
    std::vector<double> n1, h1, n2, h2;
    for (int k = 0; k < 8; ++k) {
        n1.push_back(2 * k + 1);
        h1.push_back(2 / std::cosh(1.3 * (2 * k + 1)));
        n2.push_back(2 * k + 2);
        h2.push_back(2 / std::sinh(1.1 * (2 * k + 2)));
    }
    auto& b = rings.bars(n1, h1, 0.8, "axis 1 (cos)");
    b.alpha = 0.55;
    auto& ringm = rings.markers(n2, h2, "axis 2 (sin)");
    ringm.shape = MarkerShape::ring;
    ringm.size = 6;
    rings.legend.position = LegendPos::upper_right;
    rings.ref_lines.clear();

    Axes& dots = fig.panel(0, 2);
    const auto t = linspace(-1.6, 1.6, 65);
    auto& mk =
        dots.markers(t, map(t, [](double x) { return 0.3 * std::cos(4 * x); }), "RK4, every 4th");
    mk.every = 4;
    mk.color = rgb(0xe08a00);
    auto& dl = dots.line(t, map(t, [](double x) { return 0.3 * std::cos(4 * x); }), "series");
    dl.dash = dash::dashed();
    dl.width = 1.2;
    dots.vline(0).dash = dash::dotted();
    dots.legend.position = LegendPos::lower_center;
    dots.legend.columns = 2;

    Axes& img = fig.panel(2, 2);
    img.artists.clear();
    img.image(gradient(64, 48)).extent = std::array<double, 4>{-1, 1, -0.4, 0.6};
    img.text(0, 0.65, "3D view here", Coords::data).halign = HAlign::center;
    img.text(0.03, 0.95, "(i)", Coords::axes).valign = VAlign::top;
    return fig;
}

Figure two_rows() {
    Figure fig(2, 3, 10, 4);
    fig.share_y = true;
    const double periods[3] = {8, 16, 32};
    for (int c = 0; c < 3; ++c) {
        const double T = periods[c];
        Axes& top = fig.panel(0, c);
        const auto t = linspace(0, T, 400);
        const double sharp = 1 + 2 * c;
        const auto w1 =
            map(t, [&](double x) { return 0.8 * std::cos(2 * std::numbers::pi * x / T); });
        const auto w2 = map(t, [&](double x) {
            return std::tanh(sharp * std::sin(2 * std::numbers::pi * x / T)) / std::tanh(sharp);
        });
        const auto w3 =
            map(t, [&](double x) { return 0.6 + 0.4 * std::cos(4 * std::numbers::pi * x / T); });
        const char* names[3] = {"<i>ω</i>₁", "<i>ω</i>₂", "<i>ω</i>₃"};
        const std::vector<double>* ws[3] = {&w1, &w2, &w3};
        for (int k = 0; k < 3; ++k) {
            top.line(t, *ws[k], names[k]).color = fig.style.cycle[k];
            auto& m = top.markers(t, *ws[k], names[k]);
            m.every = 12;
            m.size = 3.5;
            m.color = fig.style.cycle[k];
        }
        top.x.min = 0;
        top.x.max = T;
        top.x.ticks = {0, T / 2, T};
        top.vline(T / 2);
        top.hline(0);
        top.legend.show = c == 0;
        top.legend.columns = 3;
        top.legend.position = LegendPos::lower_center;
        if (c == 0) top.y.label = "angular velocity";
        top.x.label = "time (<i>T</i> = " + std::to_string(int(T)) + ")";

        Axes& bottom = fig.panel(1, c);
        bottom.y.scale = Scale::log;
        bottom.y.min = 1e-3;
        bottom.y.max = 10;
        bottom.x.min = 0;
        bottom.x.max = 4;
        const double d = 2 * std::numbers::pi / T;
        std::vector<double> f1, a1, f3, a3, f2, a2;
        for (int n = 0; d * n <= 4; ++n) {
            const double f = d * n, weight = 2 * d / std::cosh(T * f / 8);
            (n % 2 ? f3 : f1).push_back(f);
            (n % 2 ? a3 : a1).push_back(weight);
            if (n % 2) {
                f2.push_back(f);
                a2.push_back(1.2 * weight);
            }
        }
        auto& b1 = bottom.bars(f1, a1, 0.6 * d, "axis 1");
        b1.color = fig.style.cycle[1];
        b1.alpha = 0.45;
        auto& b3 = bottom.bars(f3, a3, 0.6 * d, "axis 3");
        b3.color = fig.style.cycle[0];
        b3.alpha = 0.45;
        auto& r = bottom.markers(f2, a2, "axis 2");
        r.shape = MarkerShape::ring;
        r.size = 6;
        r.color = fig.style.cycle[2];
        const auto f = linspace(0.02, 4, 100);
        auto& e = bottom.line(f, map(f, [&](double x) { return 2 * d / std::sinh(T * x / 8); }),
                              "Δ<i>Ω</i>/sinh(⋯)");
        e.dash = dash::dashed();
        e.width = 1.1;
        e.color = fig.style.cycle[3];
        bottom.legend.show = c == 0 || c == 2;
        if (c == 0) bottom.y.label = "spectral weight";
        bottom.x.label = "frequency";
    }
    return fig;
}

Figure grid_12(int points) {
    Figure fig(3, 4, 10, 6);
    fig.suptitle = "Validation: one period, spectral line against RK4 dots";
    const auto t = linspace(0, 2 * std::numbers::pi, points);
    for (int p = 0; p < 12; ++p) {
        Axes& ax = fig.panels[p];
        const double e = 0.1 + 0.08 * p;
        ax.title = "(+1, " + minus_sign + "1): <i>ε</i> = " + std::to_string(e).substr(0, 4);
        const auto y =
            map(t, [&](double x) { return e * std::cos(x) + 0.2 * e * std::cos(3 * x); });
        ax.area(t, y, 0).color = rgb(0x2a9d3b);
        ax.line(t, y, "spectral");
        ax.markers(t, y, "RK4").every = std::max(1, points / 30);
        ax.legend.show = p == 0;
    }
    return fig;
}

Figure image_panels() {
    Figure fig(1, 2, 8, 3.5);
    Axes& view = fig.panel(0, 0);
    view.title = "3D view (an ImageSource)";
    view.decorations = false;
    view.box_aspect = 1;
    view.background = rgb(0xeef2f7);
    view.image_source(ball, "body").swatch = rgb(0xe08a00);
    view.legend.position = LegendPos::lower_right;
    Axes& plot = fig.panel(0, 1);
    const auto t = linspace(0, 2 * std::numbers::pi, 200);
    plot.line(t, map(t, [](double x) { return std::sin(x); }), "<i>ω</i>₁");
    plot.x.label = "time";
    return fig;
}

}  // namespace quartic::plot::demo
