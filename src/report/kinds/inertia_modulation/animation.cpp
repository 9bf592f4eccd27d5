// SPDX-License-Identifier: BSD-3-Clause
// kind: inertia_modulation, the animation capability (kinds/animation.hpp), as the
// attitude kind's: `animation_frames` frames, frame k at t_k = k t_end / (frames − 1) of
// each row, shown at the sample nearest t_k. Per row the 3D view on the left (the masses
// at p(t), the attitude from RK4, L up) and ω1, ω2, ω3 traced from 0 up to that sample
// on the right over the row's [0, t_end], the deployments shaded. A frame depends on k
// alone, so the pipeline draws them on several threads and encodes them in order.
#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "plot/markup.hpp"
#include "report/experiment.hpp"
#include "report/kinds/inertia_modulation/draw.hpp"
#include "report/kinds/inertia_modulation/spec.hpp"
#include "report/kinds/inertia_modulation/view.hpp"

namespace quartic::report {
namespace {

// The sample nearest t.
std::size_t nearest(const std::vector<double>& t, double x) {
    const std::size_t i = std::size_t(std::lower_bound(t.begin(), t.end(), x) - t.begin());
    if (i == 0) return 0;
    if (i == t.size()) return i - 1;
    return x - t[i - 1] <= t[i] - x ? i - 1 : i;
}

// ω traced up to sample i, a marker at its end, the deployments shaded; no legend (the
// colours are the figure's).
void draw_traced(plot::Axes& w, const ModulationRow& row, const ModulationRowResult& r,
                 std::size_t i, const plot::Style& style) {
    double top = 0;
    for (const core::Vec3& v : r.omega)
        for (double c : v) top = std::max(top, std::abs(c));
    detail::shade_deployments(w, row, -1.15 * top, 1.15 * top, style);
    const std::vector<double> t(r.t.begin(), r.t.begin() + std::ptrdiff_t(i + 1));
    for (std::size_t a = 0; a < 3; ++a) {
        std::vector<double> y;
        for (std::size_t k = 0; k <= i; ++k) y.push_back(r.omega[k][a]);
        const plot::Color c = detail::axis_colour(int(a) + 1, style);
        w.line(t, y).color = c;
        auto& m = w.markers({t.back()}, {y.back()});
        m.color = c;
        m.size = 1.4 * style.lines.marker_size;
    }
    w.hline(0);
    w.x.min = 0;
    w.x.max = row.t_end;
    w.x.margin = 0;
    w.y.label = plot::italic("ω");
    w.legend.show = false;
}

}  // namespace

std::optional<AnimationPlan> animation(const InertiaModulationSpec& spec) {
    if (spec.animation.empty()) return std::nullopt;
    return AnimationPlan{spec.animation_width, spec.animation_height, spec.animation_frames,
                         spec.animation_fps, spec.animation};
}

// The registry refuses what no writer can take (MP4 with an odd side) for every kind.
void set_animation(InertiaModulationSpec& spec, const std::vector<AnimationFormat>& formats) {
    spec.animation = formats;
}

plot::Figure animation_frame(const Experiment& e, const InertiaModulationSpec& spec,
                             const InertiaModulationResult& r, const plot::Style& style, int k) {
    const int n = int(r.rows.size());
    const double dpi = spec.animation_width / 8.0;  // 8 inches wide, as the attitude kind's
    plot::Figure fig(n, 2, 8, spec.animation_height / dpi);
    fig.dpi = dpi;
    fig.style = style;
    fig.suptitle = plot::escape_markup(e.figure.title.empty() ? e.name : e.figure.title);
    const double f = double(k) / (spec.animation_frames - 1);
    for (int b = 0; b < n; ++b) {
        const ModulationRow& row = spec.rows[std::size_t(b)];
        const ModulationRowResult& x = r.rows[std::size_t(b)];
        const std::size_t i = nearest(x.t, f * row.t_end);
        detail::draw_modulation_view(fig.panel(b, 0), row, x, i, style, detail::frame_samples);
        plot::Axes& w = fig.panel(b, 1);
        draw_traced(w, row, x, i, style);  // ω1, ω2, ω3 in the figure's colours
        const std::string name =
            plot::escape_markup(row.label.empty() ? fmt::format("Row {}", b + 1) : row.label);
        // No-break spaces: a title that wraps keeps "t = 50.40" on one line.
        w.title = fmt::format("{}, {}\u00a0=\u00a0{:.2f}", name, plot::italic("t"), x.t[i]);
        if (b + 1 == n) w.x.label = plot::italic("t");
    }
    return fig;
}

}  // namespace quartic::report
