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
#include "plot/layout.hpp"
#include "plot/markup.hpp"
#include "plot/ticks.hpp"
#include "render3d/shapes.hpp"
#include "render3d/transform.hpp"
#include "render3d/tube.hpp"
#include "report/figures/builders.hpp"
#include "report/figures/common.hpp"
#include "report/figures/view3d.hpp"

namespace quartic::report {
namespace {

constexpr double view_aspect = 1.45;
// The box drawn: frequency along x, distance along y (largest in front, the separatrix
// at the back), log weight up.
constexpr double X = 2.2, Y = 1.6, Z = 1.0;

struct Line {
    int n = 0;  // 0: the DC term, drawn as c0 = 2 dc
    double frequency = 0, weight = 0, envelope = 0;
};

// What the ridges are of: the backbone of an archetype (axis 0), or one principal axis of
// a torque-free body, whose quartic is eq:proof_space_class's and whose coefficients are
// in units of ω (the quartic's divided by the eq:asym_euler scaling).
struct Source {
    core::Quartic u;
    core::Vec3 moments{};
    int axis = 0;
};

// One energy of the family: the quartic's spectral parameters and the scaling of its
// coefficients (1 for an archetype). A body is in the normalized form C1 = 1, C3 = 1 − δ
// (trapped: L circles axis 1) or C3 = 1, C1 = 1 − δ (crossing: L circles axis 3), started
// at y(0) = (√C1, 0, √C3).
struct Member {
    double energy = 0;  // ε (archetype); 2 I2 E/L² − 1 (body)
    double C1 = 0, C3 = 0;
    core::SpectralParams p;
    double scale = 1;
};

Member member_at(const Source& s, LandscapeSide side, double distance) {
    Member m;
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

double envelope(const Member& m, double frequency) {
    return core::line_envelope(m.p, frequency) / m.scale;
}

struct Ridge {
    double distance = 0;
    Member m;
    std::vector<Line> lines;
};

// The ridge at one distance: every line up to frequency_max (those below the floor too:
// the JSON lists them; the scene leaves them out).
Ridge make_ridge(const Source& s, LandscapeSide side, double distance, double fmax) {
    Ridge r;
    r.distance = distance;
    r.m = member_at(s, side, distance);
    const core::SpectralParams& p = r.m.p;
    if (p.dc != 0) r.lines.push_back({0, 0, 2 * p.dc / r.m.scale, envelope(r.m, 0)});
    for (int n = 1; n * p.Omega0 <= fmax; ++n) {
        const double c = core::harmonic_coefficient(p, n);
        if (c == 0) continue;
        r.lines.push_back({n, n * p.Omega0, std::abs(c) / r.m.scale, envelope(r.m, n * p.Omega0)});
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

render3d::Mesh envelope_surface(const Source& s, LandscapeSide side, const Frame& f,
                                const SpectralLandscapeSpec& spec) {
    const std::vector<double> d =
        log_grid(spec.distance_range.lo, spec.distance_range.hi, 4 * (spec.ridges - 1) + 1);
    const int nx = 97;
    std::vector<std::vector<render3d::Vec3>> p(d.size());
    for (std::size_t j = 0; j < d.size(); ++j) {
        const Member m = member_at(s, side, d[j]);
        for (int i = 0; i < nx; ++i) {
            const double om = spec.frequency_max * i / (nx - 1);
            p[j].push_back({f.x(om), f.y(d[j]), f.z(envelope(m, om))});
        }
    }
    render3d::Mesh m;
    for (std::size_t j = 0; j < d.size(); ++j)
        for (int i = 0; i < nx; ++i) {
            const auto& a = p[j][std::size_t(i)];
            const auto& ax =
                p[j][std::size_t(std::min(i + 1, nx - 1))] - p[j][std::size_t(std::max(i - 1, 0))];
            const auto& ay = p[std::min(j + 1, d.size() - 1)][std::size_t(i)] -
                             p[j > 0 ? j - 1 : 0][std::size_t(i)];
            render3d::Vec3 nrm = render3d::cross(ax, ay);
            if (nrm.z < 0) nrm = -nrm;
            m.add_vertex(a, render3d::normalize(nrm));
        }
    for (std::size_t j = 0; j + 1 < d.size(); ++j)
        for (int i = 0; i + 1 < nx; ++i) {
            const auto k = std::uint32_t(j * nx + std::size_t(i));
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

render3d::Scene landscape_scene(const std::vector<Ridge>& ridges, const render3d::Mesh& surface,
                                const Axes3& axes, const Frame& f, const render3d::Camera& camera,
                                plot::Color colour, const plot::Style& style) {
    render3d::Scene scene;
    scene.camera = camera;
    scene.background = render3d::transparent;
    scene.ambient = {0.34, 0.34, 0.34};
    render3d::Material stick;
    stick.color = detail::rgba(colour);
    stick.specular = 0.3;
    render3d::Material base;
    base.color = render3d::rgba(0x8a93a3);
    base.specular = 0;
    const render3d::Mesh top = render3d::sphere(0.017, 10, 5);
    for (const Ridge& r : ridges) {
        const double y = f.y(r.distance);
        scene.add(render3d::tube({{0, y, 0}, {X, y, 0}}, 0.004, 8, true), {}, base);
        for (const Line& l : r.lines) {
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
    for (const auto& s : axes.segments) scene.add(render3d::tube(s, 0.005, 8, true), {}, ink);
    render3d::Material glass;
    // the side's colour mixed 60:40 with white
    glass.color = {0.6 * colour.r + 0.4, 0.6 * colour.g + 0.4, 0.6 * colour.b + 0.4, 0.3};
    glass.specular = 0.15;
    scene.add(surface, {}, glass);
    return scene;
}

std::vector<render3d::Vec3> frame_points(const Axes3& axes) {
    std::vector<render3d::Vec3> p;
    for (int c = 0; c < 8; ++c)
        p.push_back({(c & 1) ? X : 0, (c & 2) ? Y : 0, (c & 4) ? Z * 1.04 : 0});
    for (const auto& l : axes.labels) {
        // room for the text around the anchor
        for (const render3d::Vec3 d :
             {render3d::Vec3{0.12, 0, 0}, {-0.12, 0, 0}, {0, 0, 0.05}, {0, 0, -0.05}})
            p.push_back(l.anchor + d * std::max(1.0, l.chars / 3.0));
    }
    return p;
}

Json ridge_json(const Ridge& r) {
    Json lines = Json::array();
    for (const Line& l : r.lines)
        lines.push_back(Json::object({{"n", l.n},
                                      {"frequency", l.frequency},
                                      {"weight", l.weight},
                                      {"envelope", l.envelope}}));
    const core::SpectralParams& p = r.m.p;
    return Json::object({{"distance", r.distance},
                         {"epsilon", r.m.energy},
                         {"C1", r.m.C1},
                         {"C3", r.m.C3},
                         {"scale", r.m.scale},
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

}  // namespace

BuiltFigure build_figure(const Experiment& e, const SpectralLandscapeSpec& spec,
                         const plot::Style& style) {
    const core::Archetype a{spec.sigma, spec.gamma};
    const Source source{spec.axis == 0 ? core::backbone_quartic(a) : core::Quartic{}, spec.moments,
                        spec.axis};
    const int np = int(spec.sides.size());
    BuiltFigure out;
    out.figure = detail::make_figure(e, style, 1, np, np);
    out.figure.print_dpi = detail::view_print_dpi;
    const std::vector<double> d =
        log_grid(spec.distance_range.lo, spec.distance_range.hi, spec.ridges);
    std::vector<std::vector<Ridge>> sides;
    double largest = 0;
    for (LandscapeSide s : spec.sides) {
        std::vector<Ridge> rs;
        for (double x : d) rs.push_back(make_ridge(source, s, x, spec.frequency_max));
        for (const Ridge& r : rs)
            for (const Line& l : r.lines) largest = std::max(largest, l.weight);
        sides.push_back(std::move(rs));
    }
    Frame f;
    f.fmax = spec.frequency_max;
    f.log_lo = std::log10(spec.distance_range.lo);
    f.log_hi = std::log10(spec.distance_range.hi);
    f.z_lo = std::log10(spec.weight_floor);
    f.z_hi = std::ceil(std::log10(largest));
    if (f.z_hi <= f.z_lo) f.z_hi = f.z_lo + 1;
    const Axes3 axes = landscape_axes(f, spec, style);
    const render3d::Camera camera = detail::fit_orbit_camera(frame_points(axes), spec.azimuth,
                                                             spec.elevation, view_aspect, 3.5);
    for (int s = 0; s < np; ++s) {
        const plot::Color colour = detail::rank_colour(
            spec.sides[std::size_t(s)] == LandscapeSide::trapped ? 1 : 3, style);
        auto scene = std::make_shared<const render3d::Scene>(landscape_scene(
            sides[std::size_t(s)], envelope_surface(source, spec.sides[std::size_t(s)], f, spec),
            axes, f, camera, colour, style));
        plot::Axes& ax = out.figure.panel(0, s);
        detail::draw_view(ax, std::move(scene), {}, view_aspect, style);
        ax.title = side_title(spec.sides[std::size_t(s)], a, spec.axis);
    }
    const plot::FigureLayout layout = plot::compute_layout(out.figure);
    Json panels = Json::array();
    for (int s = 0; s < np; ++s) {
        const auto labels =
            detail::anchored_labels(camera, view_aspect, axes.labels,
                                    layout.panels[std::size_t(s)].box.h, style.font.annotation);
        detail::add_view_labels(out.figure.panel(0, s), labels, style);
        Json ridges = Json::array();
        for (const Ridge& r : sides[std::size_t(s)]) ridges.push_back(ridge_json(r));
        const render3d::Camera& c = camera;
        panels.push_back(Json::object(
            {{"side", std::string(to_string(spec.sides[std::size_t(s)]))},
             {"separatrix_energy", spec.axis == 0 ? core::separatrix_energy(source.u) : 0.0},
             {"camera", Json::object({{"azimuth", spec.azimuth},
                                      {"elevation", spec.elevation},
                                      {"fov_y_degrees", c.fov_y_degrees},
                                      {"eye", Json::array({c.eye.x, c.eye.y, c.eye.z})},
                                      {"target", Json::array({c.target.x, c.target.y, c.target.z})},
                                      {"up", Json::array({c.up.x, c.up.y, c.up.z})},
                                      {"aspect", view_aspect}})},
             {"labels", detail::labels_json(labels)},
             {"ridges", std::move(ridges)}}));
    }
    out.data = Json::object(
        {{"sigma", spec.sigma},
         {"gamma", spec.gamma},
         {"axis", spec.axis},
         {"moments", Json::array({spec.moments[0], spec.moments[1], spec.moments[2]})},
         {"distance_range", Json::array({spec.distance_range.lo, spec.distance_range.hi})},
         {"frequency_max", spec.frequency_max},
         {"weight_floor", spec.weight_floor},
         {"weight_axis", Json::array({std::pow(10.0, f.z_lo), std::pow(10.0, f.z_hi)})},
         {"panels", std::move(panels)}});
    return out;
}

}  // namespace quartic::report
