// SPDX-License-Identifier: BSD-3-Clause
// Frames of the attitude animations (attitude_animation.hpp).
#include "report/figures/attitude_animation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <thread>
#include <variant>

#include <fmt/format.h>

#include "core/grid.hpp"
#include "plot/markup.hpp"
#include "plot/render.hpp"
#include "report/parallel.hpp"
#include "video/gif.hpp"
#include "video/mp4.hpp"
#include "report/figures/attitude_view.hpp"

namespace quartic::report::detail {

bool animation_encoders_available() { return true; }

// One body: its solution, the trail tip and ω sampled over the whole span once; a frame
// takes the samples up to its time.
struct AttitudeAnimation::Body {
    explicit Body(const AttitudeBody& b) : s(b) {}
    AttitudeSolution s;
    double span = 0;
    std::vector<double> trail_t;
    std::vector<render3d::Vec3> trail;
    std::vector<double> line_t;
    std::array<std::vector<double>, 3> omega;  // per body axis, at line_t
    double top = 0;                            // the ω axis' half height
    ViewSettings view;
};

namespace {

constexpr double view_aspect = 1.0;

}  // namespace

AttitudeAnimation::AttitudeAnimation(const Experiment& e, const AttitudeSpec& spec,
                                     const plot::Style& style)
    : e_(&e), spec_(&spec), style_(style) {
    for (const AttitudeBody& b : spec.bodies) {
        auto body = std::make_unique<Body>(b);
        body->span = spec.animation_periods * b.T;
        if (spec.trail > 0) {
            body->trail_t = trail_times(body->s, body->span);
            body->trail = tip_path(body->s, spec.trail, body->trail_t);
        }
        body->line_t = core::linear_grid(0, body->span, std::max(spec.samples, 2));
        double m = 0;
        for (double t : body->line_t) {
            const core::Vec3 w = body->s.attitude.body().omega(t);
            for (int a = 0; a < 3; ++a) {
                body->omega[std::size_t(a)].push_back(w[std::size_t(a)]);
                m = std::max(m, std::abs(w[std::size_t(a)]));
            }
        }
        body->top = 1.12 * std::max(m, 1e-300);
        body->view = {spec.azimuth, spec.elevation, spec.trail, view_aspect, {}};
        body->view.camera = fit_camera(body->s, body->view, body->span);
        bodies_.push_back(std::move(body));
    }
}

AttitudeAnimation::~AttitudeAnimation() = default;

double AttitudeAnimation::time(int b, int k) const {
    return bodies_[std::size_t(b)]->span * k / (frame_count() - 1);
}

plot::Figure AttitudeAnimation::figure(int k) const {
    const int nb = int(bodies_.size());
    // 8 inches wide whatever the pixel size, so that text keeps its proportion.
    const double dpi = width() / 8.0;
    plot::Figure fig(nb, 2, 8, height() / dpi);
    fig.dpi = dpi;
    fig.style = style_;
    const double f = double(k) / (frame_count() - 1) * spec_->animation_periods;
    fig.suptitle = plot::escape_markup(e_->figure.title.empty() ? e_->name : e_->figure.title) +
                   fmt::format("   {} = {:.3f} {}", plot::italic("t"), f, plot::italic("T"));
    for (int b = 0; b < nb; ++b) {
        const Body& body = *bodies_[std::size_t(b)];
        const AttitudeSolution& s = body.s;
        const double t = time(b, k);
        const core::Matrix3 R = s.attitude.rotation(t);
        const ViewSettings& view = body.view;
        std::vector<render3d::Vec3> trail;
        for (std::size_t i = 0; i < body.trail_t.size() && body.trail_t[i] < t; ++i)
            trail.push_back(body.trail[i]);
        if (spec_->trail > 0) trail.push_back(s.tip(R, spec_->trail));
        plot::Axes& v = fig.panel(b, 0);
        draw_view(
            v, std::make_shared<const render3d::Scene>(attitude_scene(s, R, trail, view, style_)),
            view_labels(s, R, view, style_), view_aspect, style_);
        const AttitudeBody& ab = *s.body;
        v.y.label =
            plot::escape_markup(ab.label.empty() ? std::string(to_string(ab.shape)) : ab.label);
        plot::Axes& w = fig.panel(b, 1);
        std::vector<double> tt;
        std::array<std::vector<double>, 3> ww;
        for (std::size_t i = 0; i < body.line_t.size() && body.line_t[i] < t; ++i) {
            tt.push_back(body.line_t[i]);
            for (int a = 0; a < 3; ++a) ww[std::size_t(a)].push_back(body.omega[std::size_t(a)][i]);
        }
        const core::Vec3 now = s.attitude.body().omega(t);
        tt.push_back(t);
        for (int a = 0; a < 3; ++a) ww[std::size_t(a)].push_back(now[std::size_t(a)]);
        static const char* roles[] = {"major", "intermediate", "minor"};
        for (int r = 1; r <= 3; ++r) {
            const int a = s.axis_of_rank[std::size_t(r - 1)];
            const std::string label =
                fmt::format("{}{} (axis {}, {})", plot::italic("ω"),
                            plot::sub(std::to_string(a + 1), style_.font.legend), r, roles[r - 1]);
            auto& line = w.line(tt, ww[std::size_t(a)], b == 0 ? label : "");
            line.color = rank_colour(r, style_);
            auto& m = w.markers({t}, {now[std::size_t(a)]}, b == 0 ? label : "");
            m.color = rank_colour(r, style_);
            m.size = 1.4 * style_.lines.marker_size;
        }
        w.hline(0);
        w.x.min = 0;
        w.x.max = body.span;
        w.x.margin = 0;
        w.y.min = -body.top;
        w.y.max = body.top;
        w.x.label = plot::italic("t");
        w.y.label = plot::italic("ω");
        w.legend.show = b == 0;
        w.legend.position = plot::LegendPos::outside_right;
    }
    return fig;
}

plot::Raster AttitudeAnimation::frame(int k) const { return plot::render_raster(figure(k)); }

}  // namespace quartic::report::detail

namespace quartic::report {
namespace {

std::unique_ptr<video::AnimationWriter> animation_writer(AnimationFormat f, int width, int height,
                                                         int fps) {
    if (f == AnimationFormat::gif) return std::make_unique<video::GifEncoder>(width, height, fps);
    return std::make_unique<video::Mp4Encoder>(width, height, fps);
}

}  // namespace

std::vector<OutputFile> animation_outputs(const Rendered& r, const FrameDone& frame_done,
                                          int workers) {
    const auto* spec = std::get_if<AttitudeSpec>(&r.experiment.spec);
    if (!spec || spec->animation.empty()) return {};
    const Experiment& e = r.experiment;
    const detail::AttitudeAnimation clip(e, *spec, r.built.figure.style);
    // Each frame rendered once and handed to every writer, in the order asked: the clip is
    // never held whole.
    std::vector<std::unique_ptr<video::AnimationWriter>> writers;
    for (AnimationFormat f : spec->animation)
        writers.push_back(animation_writer(f, clip.width(), clip.height(), clip.fps()));
    // Frames are drawn ahead on worker threads (each with its own GL context) while this
    // one encodes them in order: drawing is most of a frame's time, and the 3D part alone
    // leaves a core idle. A frame depends on k alone, so the bytes do not depend on the
    // number of workers.
    if (workers <= 0) workers = int(std::clamp(std::thread::hardware_concurrency(), 1u, 4u));
    ordered_pipeline(
        clip.frame_count(), workers, 2 * workers, [&](int k) { return clip.frame(k); },
        [&](int, const plot::Raster& frame) {
            const video::Frame view{frame.pixels.data(), frame.width, frame.height, frame.stride()};
            for (const auto& w : writers) w->add(view);
            if (frame_done) frame_done();
        });
    std::vector<OutputFile> files;
    for (std::size_t i = 0; i < writers.size(); ++i)
        files.push_back(
            {e.name + "." + std::string(to_string(spec->animation[i])), writers[i]->finish()});
    return files;
}

std::vector<std::string> animation_names(const Experiment& e) {
    std::vector<std::string> names;
    if (const auto* spec = std::get_if<AttitudeSpec>(&e.spec))
        for (AnimationFormat f : spec->animation)
            names.push_back(e.name + "." + std::string(to_string(f)));
    return names;
}

std::optional<AnimationInfo> animation_info(const Experiment& e) {
    const auto* spec = std::get_if<AttitudeSpec>(&e.spec);
    if (!spec || spec->animation.empty()) return std::nullopt;
    return AnimationInfo{spec->animation_width, spec->animation_height, spec->animation_frames,
                         spec->animation_fps};
}

int animation_frame_count(const Experiment& e) {
    const auto info = animation_info(e);
    return info ? info->frames : 0;
}

void set_animation(Experiment& e, const std::vector<AnimationFormat>& formats) {
    auto* spec = std::get_if<AttitudeSpec>(&e.spec);
    if (!spec) return;
    // H.264 in yuv420p halves the chroma planes: an MP4's sides must be even (the reader
    // checks the same for the YAML's own list).
    const bool mp4 =
        std::find(formats.begin(), formats.end(), AnimationFormat::mp4) != formats.end();
    if (mp4 && (spec->animation_width % 2 != 0 || spec->animation_height % 2 != 0))
        throw std::invalid_argument(
            fmt::format("mp4 needs even animation sides, but {} asks for {} x {} pixels",
                        e.file.string(), spec->animation_width, spec->animation_height));
    spec->animation = formats;
}

}  // namespace quartic::report
