// SPDX-License-Identifier: BSD-3-Clause
// kind spectral_landscape (docs/design.md §2, "The spectral landscape"): the paper's
// discrete-to-continuum transition (eq:spectral_sep, eq:proof_sep_limit) as a 3D
// waterfall. One ridge per energy approaching the separatrix: sticks at nΩ0 with heights
// log10 of the coefficients (eq:spectral_osc; the DC term drawn as c0 = 2 dc at Ω = 0),
// the distance |ε − ε_sep| on a log axis, the kernel 2Ω0/(ζ cosh(κΩ/Ω_L)) (or sinh)
// through their tops as a translucent surface; the comb tightens as Ω0 → 0 while the
// kernel keeps its shape (κ → π/2). Axes with ticks and labels drawn by Pango at the
// camera's projection of their 3D anchors.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "core/rigid_body.hpp"
#include "core/spacecraft_setup.hpp"
#include "core/spectral.hpp"
#include "core/taxonomy.hpp"
#include "plot/markup.hpp"
#include "plot/ticks.hpp"
#include "render3d/shapes.hpp"
#include "render3d/transform.hpp"
#include "render3d/tube.hpp"
#include "report/experiment.hpp"
#include "report/figures/data_json.hpp"
#include "report/figures/frame.hpp"
#include "report/figures/view3d.hpp"
#include "report/json.hpp"
#include "report/kinds/spectral_landscape/spec.hpp"

namespace quartic::report {
namespace {

constexpr double view_aspect = 1.45;
// The box drawn: frequency along x, distance along y (largest in front, the separatrix
// at the back), log weight up.
constexpr double X = 2.2, Y = 1.6, Z = 1.0;

// What the ridges are of: the backbone of an archetype (axis 0), or one principal axis of
// a torque-free body, whose quartic is eq:proof_space_class's and whose coefficients are
// in units of ω (the quartic's divided by the eq:asym_euler scaling).
struct Source {
    core::Quartic u;
    core::Vec3 moments{};
    int axis = 0;
};

// The energy at `distance` (LandscapeRidge), without its lines.
LandscapeRidge member_at(const Source& s, LandscapeSide side, double distance) {
    LandscapeRidge m;
    m.distance = distance;
    if (s.axis == 0) {
        const double sep = core::separatrix_energy(s.u);
        m.energy = side == LandscapeSide::trapped ? sep - distance : sep + distance;
        m.p = core::spectral_params(s.u, m.energy);
        return m;
    }
    m.C1 = side == LandscapeSide::trapped ? 1 : 1 - distance;
    m.C3 = side == LandscapeSide::trapped ? 1 - distance : 1;
    const core::Vec3 k = core::scaled_rate_factors(s.moments);
    const core::Vec3 w0{std::sqrt(m.C1) / k[0], 0, std::sqrt(m.C3) / k[2]};
    const core::TorqueFreeBody body(s.moments, w0);
    const core::BodyAxis& a = body.axes()[std::size_t(s.axis - 1)];
    m.energy = 2 * s.moments[1] * body.E() / body.L2() - 1;
    m.p = a.params;
    m.scale = std::abs(a.scale);
    return m;
}

double envelope(const LandscapeRidge& m, double frequency) {
    return core::line_envelope(m.p, frequency) / m.scale;
}

// The ridge at one distance: every line up to frequency_max (those below the floor too:
// the JSON lists them; the scene leaves them out).
LandscapeRidge make_ridge(const Source& s, LandscapeSide side, double distance, double fmax) {
    LandscapeRidge r = member_at(s, side, distance);
    const core::SpectralParams& p = r.p;
    if (p.dc != 0) r.lines.push_back({0, 0, 2 * p.dc / r.scale, envelope(r, 0)});
    for (int n = 1; n * p.Omega0 <= fmax; ++n) {
        const double c = core::harmonic_coefficient(p, n);
        if (c == 0) continue;
        r.lines.push_back({n, n * p.Omega0, std::abs(c) / r.scale, envelope(r, n * p.Omega0)});
    }
    return r;
}

std::vector<double> log_grid(double lo, double hi, int n) {
    std::vector<double> v;
    for (int i = 0; i < n; ++i)
        v.push_back(i == n - 1 ? hi : lo * std::pow(hi / lo, double(i) / (n - 1)));
    v.front() = lo;
    return v;
}

// A side: its ridges at `d`, and the kernel on the surface's grid, 4 distances per ridge
// spacing by 97 frequencies.
LandscapePanel panel_of(const Source& s, LandscapeSide side, const std::vector<double>& d,
                        const SpectralLandscapeSpec& spec) {
    LandscapePanel panel;
    panel.side = side;
    for (double x : d) panel.ridges.push_back(make_ridge(s, side, x, spec.frequency_max));
    panel.surface_distances =
        log_grid(spec.distance_range.lo, spec.distance_range.hi, 4 * (spec.ridges - 1) + 1);
    const int nx = 97;
    for (int i = 0; i < nx; ++i)
        panel.surface_frequencies.push_back(spec.frequency_max * i / (nx - 1));
    for (double x : panel.surface_distances) {
        const LandscapeRidge m = member_at(s, side, x);
        std::vector<double>& row = panel.surface.emplace_back();
        for (double om : panel.surface_frequencies) row.push_back(envelope(m, om));
    }
    return panel;
}

// The map from the data to the box.
struct Frame {
    double fmax = 1, log_lo = 0, log_hi = 1, z_lo = 0, z_hi = 1;
    double x(double f) const { return X * f / fmax; }
    // the largest distance in front (y = 0), the smallest at the back (y = Y)
    double y(double d) const { return Y * (log_hi - std::log10(d)) / (log_hi - log_lo); }
    double z(double w) const {
        if (!(w > 0)) return 0;
        return std::clamp(Z * (std::log10(w) - z_lo) / (z_hi - z_lo), 0.0, 1.04 * Z);
    }
};

Frame frame_of(const SpectralLandscapeSpec& spec, const SpectralLandscapeResult& r) {
    Frame f;
    f.fmax = spec.frequency_max;
    f.log_lo = std::log10(spec.distance_range.lo);
    f.log_hi = std::log10(spec.distance_range.hi);
    f.z_lo = r.weight_log_lo;
    f.z_hi = r.weight_log_hi;
    return f;
}

render3d::Mesh envelope_surface(const LandscapePanel& panel, const Frame& f) {
    const std::vector<double>& d = panel.surface_distances;
    const std::size_t nx = panel.surface_frequencies.size();
    std::vector<std::vector<render3d::Vec3>> p(d.size());
    for (std::size_t j = 0; j < d.size(); ++j)
        for (std::size_t i = 0; i < nx; ++i)
            p[j].push_back(
                {f.x(panel.surface_frequencies[i]), f.y(d[j]), f.z(panel.surface[j][i])});
    render3d::Mesh m;
    for (std::size_t j = 0; j < d.size(); ++j)
        for (std::size_t i = 0; i < nx; ++i) {
            const auto& a = p[j][i];
            const auto& ax = p[j][std::min(i + 1, nx - 1)] - p[j][i > 0 ? i - 1 : 0];
            const auto& ay = p[std::min(j + 1, d.size() - 1)][i] - p[j > 0 ? j - 1 : 0][i];
            render3d::Vec3 nrm = render3d::cross(ax, ay);
            if (nrm.z < 0) nrm = -nrm;
            m.add_vertex(a, render3d::normalize(nrm));
        }
    for (std::size_t j = 0; j + 1 < d.size(); ++j)
        for (std::size_t i = 0; i + 1 < nx; ++i) {
            const auto k = std::uint32_t(j * nx + i);
            m.add_triangle(k, k + 1, k + std::uint32_t(nx) + 1);
            m.add_triangle(k, k + std::uint32_t(nx) + 1, k + std::uint32_t(nx));
        }
    return m;
}

// Visible characters of markup: tags left out, an entity one character.
int visible_chars(const std::string& markup) {
    int n = 0;
    bool tag = false, entity = false;
    for (unsigned char c : markup) {
        if (tag) {
            tag = c != '>';
            continue;
        }
        if (entity) {
            entity = c != ';';
            continue;
        }
        if (c == '<') {
            tag = true;
            continue;
        }
        if (c == '&') {
            entity = true;
            ++n;
            continue;
        }
        if ((c & 0xc0) != 0x80) ++n;
    }
    return n;
}

struct Axes3 {
    std::vector<detail::AnchoredLabel> labels;
    std::vector<std::vector<render3d::Vec3>> segments;  // axis lines and tick marks
};

Axes3 landscape_axes(const Frame& f, const SpectralLandscapeSpec& spec, const plot::Style& style) {
    Axes3 a;
    const plot::Color ink = style.text;
    const auto add = [&](std::string markup, render3d::Vec3 at) {
        const int chars = visible_chars(markup);
        a.labels.push_back({std::move(markup), ink, at, chars});
    };
    // frequency: along the front edge
    a.segments.push_back({{0, 0, 0}, {X, 0, 0}});
    const auto fx = plot::linear_ticks(0, spec.frequency_max, 6);
    const double step = fx.size() > 1 ? fx[1] - fx[0] : spec.frequency_max;
    for (double v : fx) {
        if (v < 0 || v > spec.frequency_max) continue;
        a.segments.push_back({{f.x(v), 0, 0}, {f.x(v), -0.05, 0}});
        add(plot::format_linear_tick(v, step, style.font.annotation), {f.x(v), -0.14, 0});
    }
    add(fmt::format("frequency {}", plot::italic("Ω")), {X / 2, -0.34, 0});
    // distance: along the right edge
    a.segments.push_back({{X, 0, 0}, {X, Y, 0}});
    const auto dy = plot::log_ticks(spec.distance_range.lo, spec.distance_range.hi, 5);
    for (double v : dy) {
        if (v < spec.distance_range.lo * (1 - 1e-12) || v > spec.distance_range.hi * (1 + 1e-12))
            continue;
        a.segments.push_back({{X, f.y(v), 0}, {X + 0.05, f.y(v), 0}});
        add(plot::format_log_tick(v, style.font.annotation), {X + 0.2, f.y(v), 0});
    }
    add(spec.axis > 0 ? plot::italic("δ")
                      : fmt::format("|{0} − {0}{1}|", plot::italic("ε"),
                                    plot::sub("sep", style.font.annotation)),
        {X + 0.5, Y / 2, 0});
    // weight: up beside the front left corner, clear of the sticks
    constexpr double wx = -0.12;
    a.segments.push_back({{wx, 0, 0}, {wx, 0, Z}});
    const auto wz = plot::log_ticks(std::pow(10.0, f.z_lo), std::pow(10.0, f.z_hi), 6);
    for (double v : wz) {
        const double z = f.z(v);
        if (z < -1e-9 || z > Z + 1e-9) continue;
        a.segments.push_back({{wx, 0, z}, {wx - 0.05, 0, z}});
        add(plot::format_log_tick(v, style.font.annotation), {wx - 0.22, 0, z});
    }
    // c_n in class 1 (σ = +1), s_n in class 2 (eq:spectral_osc)
    add(fmt::format("weight |{}{}|",
                    plot::italic((spec.axis == 0 ? spec.sigma > 0 : spec.axis != 2) ? "c" : "s"),
                    plot::sub(plot::italic("n"), style.font.annotation)),
        {wx, 0, Z + 0.12});
    return a;
}

render3d::Scene landscape_scene(const LandscapePanel& panel, const SpectralLandscapeResult& r,
                                const Frame& f, plot::Color colour, const plot::Style& style) {
    render3d::Scene scene;
    scene.camera = r.camera;
    scene.background = render3d::transparent;
    scene.ambient = {0.34, 0.34, 0.34};
    render3d::Material stick;
    stick.color = detail::rgba(colour);
    stick.specular = 0.3;
    render3d::Material base;
    base.color = render3d::rgba(0x8a93a3);
    base.specular = 0;
    const render3d::Mesh top = render3d::sphere(0.017, 10, 5);
    for (const LandscapeRidge& ridge : panel.ridges) {
        const double y = f.y(ridge.distance);
        scene.add(render3d::tube({{0, y, 0}, {X, y, 0}}, 0.004, 8, true), {}, base);
        for (const LandscapeLine& l : ridge.lines) {
            const double z = f.z(l.weight);
            if (z <= 0) continue;
            const render3d::Vec3 at{f.x(l.frequency), y, 0};
            scene.add(render3d::cylinder(0.009, z, 8),
                      render3d::translation(at + render3d::Vec3{0, 0, z / 2}), stick);
            scene.add(top, render3d::translation(at + render3d::Vec3{0, 0, z}), stick);
        }
    }
    render3d::Material ink;
    ink.color = detail::rgba(style.text);
    ink.specular = 0;
    for (const auto& s : r.axis_segments) scene.add(render3d::tube(s, 0.005, 8, true), {}, ink);
    render3d::Material glass;
    // the side's colour mixed 60:40 with white
    glass.color = {0.6 * colour.r + 0.4, 0.6 * colour.g + 0.4, 0.6 * colour.b + 0.4, 0.3};
    glass.specular = 0.15;
    scene.add(envelope_surface(panel, f), {}, glass);
    return scene;
}

// What the camera must show: the floor, the axes with their labels, and every panel's
// envelope surface (the sticks' tops lie on it), not the empty top of the box above the
// surface's fall with frequency.
std::vector<render3d::Vec3> frame_points(const Axes3& axes, const SpectralLandscapeResult& r,
                                         const Frame& f) {
    std::vector<render3d::Vec3> p;
    for (int c = 0; c < 4; ++c) p.push_back({(c & 1) ? X : 0, (c & 2) ? Y : 0, 0});
    for (const auto& segment : axes.segments) p.insert(p.end(), segment.begin(), segment.end());
    for (const auto& l : axes.labels) {
        // room for the text around the anchor
        for (const render3d::Vec3 d :
             {render3d::Vec3{0.12, 0, 0}, {-0.12, 0, 0}, {0, 0, 0.05}, {0, 0, -0.05}})
            p.push_back(l.anchor + d * std::max(1.0, l.chars / 3.0));
    }
    for (const LandscapePanel& panel : r.panels)
        for (std::size_t j = 0; j < panel.surface_distances.size(); ++j)
            for (std::size_t i = 0; i < panel.surface_frequencies.size(); ++i)
                p.push_back({f.x(panel.surface_frequencies[i]), f.y(panel.surface_distances[j]),
                             f.z(panel.surface[j][i])});
    return p;
}

Json ridge_json(const LandscapeRidge& r) {
    Json lines = Json::array();
    for (const LandscapeLine& l : r.lines)
        lines.push_back(Json::object({{"n", l.n},
                                      {"frequency", l.frequency},
                                      {"weight", l.weight},
                                      {"envelope", l.envelope}}));
    const core::SpectralParams& p = r.p;
    return Json::object({{"distance", r.distance},
                         {"epsilon", r.energy},
                         {"C1", r.C1},
                         {"C3", r.C3},
                         {"scale", r.scale},
                         {"regime", std::string(core::to_string(p.kind.regime))},
                         {"k", p.k},
                         {"Omega0", p.Omega0},
                         {"Omega_L", p.Omega_L},
                         {"zeta", p.zeta},
                         {"kappa", p.kappa},
                         {"T", p.T},
                         {"dc", p.dc},
                         {"weights", std::move(lines)}});
}

std::string side_title(LandscapeSide s, core::Archetype a, int axis) {
    if (axis > 0)
        return s == LandscapeSide::trapped
                   ? fmt::format("axis {}, C₁ &gt; C₃: 1 − C₃/C₁ = δ (L circles axis 1)", axis)
                   : fmt::format("axis {}, C₃ &gt; C₁: 1 − C₁/C₃ = δ (L circles axis 3)", axis);
    const std::string eps = plot::italic("ε");
    if (s == LandscapeSide::crossing) return fmt::format("crossing: {} above the barrier", eps);
    return a.sigma > 0 ? fmt::format("trapped: {} inside a well", eps)
                       : fmt::format("trapped: {} below the barrier tops", eps);
}

// The figure without the views' labels: one view a side, in a row, each of its scene.
plot::Figure unlabelled_figure(const Experiment& e, const SpectralLandscapeSpec& spec,
                               const std::vector<std::shared_ptr<const render3d::Scene>>& scenes,
                               const plot::Style& style) {
    const int np = int(spec.sides.size());
    plot::Figure fig = detail::make_figure(e, style, 1, np, np);
    const core::Archetype a{spec.sigma, spec.gamma};
    for (int s = 0; s < np; ++s) {
        plot::Axes& ax = fig.panel(0, s);
        detail::draw_view(ax, scenes[std::size_t(s)], {}, view_aspect, style);
        ax.title = side_title(spec.sides[std::size_t(s)], a, spec.axis);
    }
    return fig;
}

}  // namespace

SpectralLandscapeResult compute(const Experiment&, const SpectralLandscapeSpec& spec) {
    const core::Archetype a{spec.sigma, spec.gamma};
    const Source source{spec.axis == 0 ? core::backbone_quartic(a) : core::Quartic{}, spec.moments,
                        spec.axis};
    SpectralLandscapeResult r;
    if (spec.axis == 0) r.separatrix_energy = core::separatrix_energy(source.u);
    const std::vector<double> d =
        log_grid(spec.distance_range.lo, spec.distance_range.hi, spec.ridges);
    double largest = 0;
    for (LandscapeSide s : spec.sides) {
        r.panels.push_back(panel_of(source, s, d, spec));
        for (const LandscapeRidge& ridge : r.panels.back().ridges)
            for (const LandscapeLine& l : ridge.lines) largest = std::max(largest, l.weight);
    }
    r.weight_log_lo = std::log10(spec.weight_floor);
    r.weight_log_hi = std::ceil(std::log10(largest));
    if (r.weight_log_hi <= r.weight_log_lo) r.weight_log_hi = r.weight_log_lo + 1;
    return r;
}

// The axes' labels are sized in the style, the camera fitted to them, and each panel keeps
// the labels its view as laid out has room for (figures/view3d.hpp, laid_out_labels).
void lay_out(const Experiment& e, const SpectralLandscapeSpec& spec, SpectralLandscapeResult& r,
             const plot::Style& style) {
    const Frame f = frame_of(spec, r);
    Axes3 axes = landscape_axes(f, spec, style);
    r.camera = detail::fit_orbit_camera(frame_points(axes, r, f), spec.azimuth, spec.elevation,
                                        view_aspect, 3.5);
    r.axis_segments = std::move(axes.segments);
    const std::vector<std::shared_ptr<const render3d::Scene>> empty(
        spec.sides.size(), std::make_shared<const render3d::Scene>());
    r.labels = detail::laid_out_labels(unlabelled_figure(e, spec, empty, style),
                                       std::vector<render3d::Camera>(spec.sides.size(), r.camera),
                                       view_aspect, axes.labels, style);
}

Json figure_data(const Experiment&, const SpectralLandscapeSpec& spec,
                 const SpectralLandscapeResult& r) {
    Json panels = Json::array();
    for (std::size_t s = 0; s < r.panels.size(); ++s) {
        Json ridges = Json::array();
        for (const LandscapeRidge& ridge : r.panels[s].ridges) ridges.push_back(ridge_json(ridge));
        panels.push_back(Json::object(
            {{"side", std::string(to_string(r.panels[s].side))},
             {"separatrix_energy", r.separatrix_energy},
             {"camera", detail::camera_json(r.camera, spec.azimuth, spec.elevation, view_aspect)},
             {"labels", detail::labels_json(r.labels.at(s))},
             {"ridges", std::move(ridges)}}));
    }
    return Json::object(
        {{"sigma", spec.sigma},
         {"gamma", spec.gamma},
         {"axis", spec.axis},
         {"moments", detail::vec_json(spec.moments)},
         {"distance_range", Json::array({spec.distance_range.lo, spec.distance_range.hi})},
         {"frequency_max", spec.frequency_max},
         {"weight_floor", spec.weight_floor},
         {"weight_axis",
          Json::array({std::pow(10.0, r.weight_log_lo), std::pow(10.0, r.weight_log_hi)})},
         {"panels", std::move(panels)}});
}

plot::Figure draw(const Experiment& e, const SpectralLandscapeSpec& spec,
                  const SpectralLandscapeResult& r, const plot::Style& style) {
    const Frame f = frame_of(spec, r);
    std::vector<std::shared_ptr<const render3d::Scene>> scenes;
    for (const LandscapePanel& panel : r.panels) {
        const plot::Color colour =
            detail::rank_colour(panel.side == LandscapeSide::trapped ? 1 : 3, style);
        scenes.push_back(
            std::make_shared<const render3d::Scene>(landscape_scene(panel, r, f, colour, style)));
    }
    plot::Figure fig = unlabelled_figure(e, spec, scenes, style);
    detail::add_view_labels(fig, r.labels, style);
    return fig;
}

}  // namespace quartic::report
