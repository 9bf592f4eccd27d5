// SPDX-License-Identifier: BSD-3-Clause
// kind polhodes (docs/design.md §2, "Polhodes"): the momentum sphere in the body frame cut
// by the energy ellipsoids, each polhode the body's own L(t) over one period from the
// spectral ω(t) (core/polhode.hpp; Landau & Lifshitz §37, Fig. 50), a lit tube in the
// colour of the axis that carries the DC term (red axis 1, blue axis 3: Fig. 2's axis
// colours), the separatrix E = L²/(2 I2) through ±axis 2 in black, chosen bodies thicker
// with cones along their direction of travel, the principal axes labelled by Pango at the
// projected tips; optionally the same curves projected on a principal plane.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "core/polhode.hpp"
#include "plot/markup.hpp"
#include "render3d/shapes.hpp"
#include "render3d/transform.hpp"
#include "render3d/tube.hpp"
#include "report/experiment.hpp"
#include "report/figures/data_json.hpp"
#include "report/figures/frame.hpp"
#include "report/figures/text.hpp"
#include "report/figures/view3d.hpp"
#include "report/json.hpp"
#include "report/kinds/polhodes/spec.hpp"

namespace quartic::report {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double view_aspect = 1.0;
constexpr double axis_tip = 1.45, axis_tail = -1.25, label_at = 1.62;

// The distances drawn: the list given, else `count` levels evenly spaced in energy
// between L²/(2 I1) and L²/(2 I3) (δ = 2 I2 E/L² − 1), any within 1e-9 of the
// separatrix left out.
std::vector<double> level_deltas(const PolhodesSpec& spec) {
    if (!spec.deltas.empty()) return spec.deltas;
    const core::PolhodeRange r = core::polhode_range(spec.moments);
    std::vector<double> d;
    for (int j = 1; j <= spec.count; ++j) {
        const double x = r.lo + (r.hi - r.lo) * j / (spec.count + 1);
        if (std::abs(x) > 1e-9) d.push_back(x);
    }
    return d;
}

// Levels in the colour of their axis; bodies lighter one after another (mixed with white
// by 0, 30, 55%), so that they tell apart where they run side by side and the black
// separatrix shows against the one that hugs it.
plot::Color curve_colour(const PolhodeCurve& c, const plot::Style& style) {
    if (c.role == PolhodeRole::separatrix) return style.text;
    const plot::Color a = detail::rank_colour(c.p.dc_axis, style);
    static constexpr double white[] = {0, 0.3, 0.55};
    const double w = c.role == PolhodeRole::body ? white[std::min(c.index, 2)] : 0;
    return {a.r + w * (1 - a.r), a.g + w * (1 - a.g), a.b + w * (1 - a.b), 1};
}

double tube_radius(PolhodeRole r) {
    return r == PolhodeRole::level ? 0.009 : r == PolhodeRole::separatrix ? 0.011 : 0.019;
}

// The path of a tube: the curve's points at least `gap` apart, the first and last kept,
// scaled.
std::vector<render3d::Vec3> spaced(const core::Polhode& p, double scale, double gap) {
    std::vector<render3d::Vec3> v;
    const auto at = [&](const core::Vec3& L) {
        return render3d::Vec3{scale * L[0], scale * L[1], scale * L[2]};
    };
    v.push_back(at(p.L.front()));
    for (std::size_t j = 1; j + 1 < p.L.size(); ++j)
        if (render3d::length(at(p.L[j]) - v.back()) >= gap * scale) v.push_back(at(p.L[j]));
    v.push_back(at(p.L.back()));
    return v;
}

// The points at least 0.03 apart (a curve of the unit sphere has at most ~210 of them).
// Uniform in time, a curve beside the separatrix crowds its points where it lingers near
// ±axis 2: they would cost triangles without showing. A small loop about axis 1 or 3 (a
// body near its steady spin, T just above 2π/√C1) keeps 16 points per length instead.
std::vector<render3d::Vec3> points_of(const core::Polhode& p, double scale) {
    constexpr std::size_t fewest = 16;
    std::vector<render3d::Vec3> v = spaced(p, scale, 0.03);
    if (v.size() >= fewest) return v;
    double length = 0;
    for (std::size_t j = 1; j < p.L.size(); ++j) {
        const core::Vec3 &a = p.L[j - 1], &b = p.L[j];
        length += std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    }
    return spaced(p, scale, length / fewest);
}

render3d::Vec3 unit(int axis) {
    return {axis == 0 ? 1.0 : 0.0, axis == 1 ? 1.0 : 0.0, axis == 2 ? 1.0 : 0.0};
}

// Cones along a body's curve at four evenly spaced points, pointing the way L moves.
void add_direction_cones(render3d::Scene& scene, const core::Polhode& p,
                         const render3d::Material& m) {
    const std::size_t n = p.L.size() - 1;
    for (int k = 0; k < 4; ++k) {
        const std::size_t j = std::size_t((2 * k + 1) * n / 8);
        const core::Vec3 &a = p.L[j - 1], &b = p.L[j + 1], &c = p.L[j];
        const render3d::Vec3 tangent =
            render3d::normalize(render3d::Vec3{b[0] - a[0], b[1] - a[1], b[2] - a[2]});
        const render3d::Vec3 at{c[0], c[1], c[2]};
        const render3d::Mat3 r = render3d::rotation_between({0, 0, 1}, tangent);
        scene.add(render3d::cone(0.05, 0.12, 16), render3d::trs(at - tangent * 0.06, r), m);
    }
}

// The scene without its camera: the views copy it, sharing its meshes.
render3d::Scene polhode_scene(const std::vector<PolhodeCurve>& curves, const plot::Style& style) {
    render3d::Scene scene;
    scene.background = render3d::transparent;
    scene.ambient = {0.32, 0.32, 0.32};
    for (const PolhodeCurve& c : curves) {
        render3d::Material m;
        m.color = detail::rgba(curve_colour(c, style));
        m.specular = 0.35;
        // The separatrix rides just above the sphere, so that it shows on top of a body
        // tube that hugs it (Fig. 2's T = 32).
        const double lift = c.role == PolhodeRole::separatrix ? 1.016 : 1.0;
        scene.add(render3d::tube(points_of(c.p, lift), tube_radius(c.role), 8, false), {}, m);
        if (c.role == PolhodeRole::body) add_direction_cones(scene, c.p, m);
    }
    const render3d::ArrowStyle axis_style{0.011, 0.034, 0.11, 24};
    for (int a = 0; a < 3; ++a) {
        render3d::Material m;
        m.color = detail::rgba(detail::rank_colour(a + 1, style));
        m.specular = 0.3;
        scene.add(render3d::arrow(unit(a) * axis_tail, unit(a) * axis_tip, axis_style), {}, m);
    }
    // The sphere |L| = 1, translucent: the curves behind it show through, dimmed.
    render3d::Material glass;
    glass.color = render3d::rgba(0xc9d3e3, 0.32);
    glass.specular = 0.2;
    scene.add(render3d::sphere(0.985, 56, 28), {}, glass);
    return scene;
}

// What a view must show: the sphere, the axis arrows and the labels beyond their tips.
std::vector<render3d::Vec3> view_points() {
    std::vector<render3d::Vec3> p;
    for (int i = 0; i < 12; ++i)
        for (int j = -5; j <= 5; ++j) {
            const double az = std::numbers::pi * i / 6, el = std::numbers::pi * j / 12;
            p.push_back({std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)});
        }
    for (int a = 0; a < 3; ++a) {
        p.push_back(unit(a) * axis_tail);
        p.push_back(unit(a) * (label_at + 0.08));
    }
    return p;
}

std::vector<detail::AnchoredLabel> axis_labels(const plot::Style& style) {
    std::vector<detail::AnchoredLabel> l;
    for (int a = 0; a < 3; ++a)
        l.push_back({fmt::format("<b>{}</b>", a + 1), detail::rank_colour(a + 1, style),
                     unit(a) * label_at, 1});
    return l;
}

void draw_projection(plot::Axes& ax, const std::vector<PolhodeCurve>& curves,
                     PolhodeProjection proj, const plot::Style& style) {
    const int i = proj == PolhodeProjection::p23 ? 1 : 0;
    const int j = proj == PolhodeProjection::p12 ? 1 : 2;
    std::vector<double> cx, cy;
    for (int k = 0; k <= 256; ++k) {
        cx.push_back(std::cos(2 * std::numbers::pi * k / 256));
        cy.push_back(std::sin(2 * std::numbers::pi * k / 256));
    }
    auto& rim = ax.line(cx, cy);
    rim.color = plot::rgb(0x9aa4b4);
    rim.width = 0.8;
    rim.role = "sphere outline";
    for (const PolhodeCurve& c : curves) {  // the separatrix last: over the bodies beside it
        std::vector<double> x, y;
        for (const core::Vec3& L : c.p.L) {
            x.push_back(L[std::size_t(i)]);
            y.push_back(L[std::size_t(j)]);
        }
        auto& l = ax.line(x, y);
        l.color = curve_colour(c, style);
        l.width = c.role == PolhodeRole::level        ? 0.9
                  : c.role == PolhodeRole::separatrix ? 1.0
                                                      : 2.6;
        l.role = std::string(to_string(c.role));
    }
    const double font = style.font.label;
    const std::string norm = plot::italic("L");
    ax.x.label = fmt::format("{}/|{}|", detail::indexed("L", i + 1, true, font), norm);
    ax.y.label = fmt::format("{}/|{}|", detail::indexed("L", j + 1, true, font), norm);
    for (plot::Axis* a : {&ax.x, &ax.y}) {
        a->min = -1.08;
        a->max = 1.08;
        a->margin = 0;
        a->ticks = {-1, -0.5, 0, 0.5, 1};
    }
    ax.box_aspect = 1.0;
    ax.grid = false;
    ax.legend.show = false;
    ax.title = fmt::format("projected on the {} plane", to_string(proj));
}

void add_legend(plot::Axes& ax, const std::vector<PolhodeCurve>& curves, const plot::Style& style) {
    ax.line({nan}, {nan}, "circles axis 1 (<i>C</i>₁ &gt; <i>C</i>₃)").color =
        detail::rank_colour(1, style);
    ax.line({nan}, {nan}, "circles axis 3 (<i>C</i>₃ &gt; <i>C</i>₁)").color =
        detail::rank_colour(3, style);
    auto& sep = ax.line({nan}, {nan}, "separatrix <i>E</i> = <i>L</i>²/(2<i>I</i>₂)");
    sep.color = style.text;
    sep.width = 1.6 * style.lines.width;
    for (const PolhodeCurve& c : curves)
        if (c.role == PolhodeRole::body) {
            auto& l = ax.line({nan}, {nan},
                              fmt::format("{} (arrows: travel)", plot::escape_markup(c.label)));
            l.color = curve_colour(c, style);
            l.width = 2.6 * style.lines.width;
        }
    ax.legend.show = true;
    ax.legend.position = plot::LegendPos::outside_right;
}

Json curve_json(const PolhodeCurve& c) {
    const core::Polhode& p = c.p;
    const bool sep = c.role == PolhodeRole::separatrix;
    return Json::object({{"role", std::string(to_string(c.role))},
                         {"label", c.label},
                         {"delta", p.delta},
                         {"energy", p.energy},
                         {"dc_axis", p.dc_axis},
                         {"dc_sign", p.dc_sign},
                         {"branch", std::string(core::to_string(p.branch))},
                         {"C1", p.C1},
                         {"C3", p.C3},
                         {"T", sep ? Json() : Json(p.T)},
                         {"points", p.L.size()},
                         {"start", detail::vec_json(p.L.front())},
                         {"sphere_deviation", p.sphere_deviation},
                         {"ellipsoid_deviation", p.ellipsoid_deviation},
                         {"closure", p.closure}});
}

// The figure without the views' labels: one row of the views, each sharing the scene's
// meshes under its own camera, then the projection when asked for; the legend in the last
// panel.
plot::Figure unlabelled_figure(const Experiment& e, const PolhodesSpec& spec,
                               const PolhodesResult& r, const render3d::Scene& shared,
                               const plot::Style& style) {
    const int nv = int(spec.views.size());
    const bool projected = spec.projection != PolhodeProjection::none;
    const int cols = nv + (projected ? 1 : 0);
    plot::Figure fig = detail::make_figure(e, style, 1, cols, cols);
    for (int v = 0; v < nv; ++v) {
        const PolhodeView& view = spec.views[std::size_t(v)];
        auto scene = std::make_shared<render3d::Scene>(shared);
        scene->camera = r.cameras[std::size_t(v)];
        plot::Axes& ax = fig.panel(0, v);
        detail::draw_view(ax, std::move(scene), {}, view_aspect, style);
        ax.x.label = fmt::format("azimuth {}°, elevation {}°",
                                 plot::with_minus_signs(fmt::format("{:g}", view.azimuth)),
                                 plot::with_minus_signs(fmt::format("{:g}", view.elevation)));
    }
    if (projected) draw_projection(fig.panel(0, nv), r.curves, spec.projection, style);
    add_legend(fig.panel(0, cols - 1), r.curves, style);
    return fig;
}

}  // namespace

PolhodesResult compute(const Experiment&, const PolhodesSpec& spec) {
    const core::Vec3& I = spec.moments;
    PolhodesResult r;
    for (double d : level_deltas(spec))
        for (int sign : {1, -1})
            r.curves.push_back(
                {core::polhode_at(I, d, spec.samples, sign), PolhodeRole::level, ""});
    for (std::size_t b = 0; b < spec.bodies.size(); ++b) {
        const PolhodeBody& body = spec.bodies[b];
        r.curves.push_back({core::polhode(I, body.omega0, spec.samples), PolhodeRole::body,
                            body.label.empty() ? fmt::format("body {}", b + 1) : body.label,
                            int(b)});
    }
    for (const core::Polhode& p : core::separatrix_polhodes(I, spec.samples))
        r.curves.push_back({p, PolhodeRole::separatrix, ""});
    r.range = core::polhode_range(I);
    const std::vector<render3d::Vec3> points = view_points();
    for (const PolhodeView& view : spec.views)
        r.cameras.push_back(
            detail::fit_orbit_camera(points, view.azimuth, view.elevation, view_aspect, 1.8));
    return r;
}

// The labels go at the projected axis tips; their boxes are sized for the views as laid
// out (figures/view3d.hpp, laid_out_labels).
void lay_out(const Experiment& e, const PolhodesSpec& spec, PolhodesResult& r,
             const plot::Style& style) {
    r.labels = detail::laid_out_labels(unlabelled_figure(e, spec, r, render3d::Scene{}, style),
                                       r.cameras, view_aspect, axis_labels(style), style);
}

Json figure_data(const Experiment& e, const PolhodesSpec& spec, const PolhodesResult& r) {
    Json views = Json::array();
    for (std::size_t v = 0; v < spec.views.size(); ++v) {
        Json view = detail::camera_json(r.cameras[v], spec.views[v].azimuth,
                                        spec.views[v].elevation, view_aspect);
        view.set("labels", detail::labels_json(r.labels.at(v)));
        views.push_back(std::move(view));
    }
    Json list = Json::array();
    for (const PolhodeCurve& c : r.curves) list.push_back(curve_json(c));
    return Json::object({{"moments", detail::vec_json(spec.moments)},
                         {"delta_definition", "2 I2 E / L^2 - 1"},
                         {"delta_range", Json::array({r.range.lo, r.range.hi})},
                         {"normalization", "|L| = 1"},
                         {"projection", std::string(to_string(spec.projection))},
                         {"tolerance", e.figure.tolerance},
                         {"views", std::move(views)},
                         {"curves", std::move(list)}});
}

std::vector<Metric> figure_metrics(const Experiment& e, const PolhodesSpec&,
                                   const PolhodesResult& r) {
    const double tol = e.figure.tolerance;
    // The largest over the curves.
    double sphere = 0, ellipsoid = 0, closure = 0;
    for (const PolhodeCurve& c : r.curves) {
        sphere = std::max(sphere, c.p.sphere_deviation);
        ellipsoid = std::max(ellipsoid, c.p.ellipsoid_deviation);
        closure = std::max(closure, c.p.closure);
    }
    return {{"polhodes: largest | |L|² − 1 | on the sphere", sphere, tol, 0},
            {"polhodes: largest relative distance from the energy ellipsoid", ellipsoid, tol, 0},
            {"polhodes: largest |L(T) − L(0)| after one period", closure, tol, 0}};
}

plot::Figure draw(const Experiment& e, const PolhodesSpec& spec, const PolhodesResult& r,
                  const plot::Style& style) {
    plot::Figure fig = unlabelled_figure(e, spec, r, polhode_scene(r.curves, style), style);
    detail::add_view_labels(fig, r.labels, style);
    return fig;
}

}  // namespace quartic::report
