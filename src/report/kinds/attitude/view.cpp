// SPDX-License-Identifier: BSD-3-Clause
// The 3D view of a torque-free body for the attitude kind (view.hpp).
#include "report/kinds/attitude/view.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <utility>

#include <fmt/format.h>

#include "plot/markup.hpp"
#include "render3d/shapes.hpp"
#include "render3d/transform.hpp"
#include "render3d/tube.hpp"

namespace quartic::report::detail {
namespace {

// How far beyond an arrow tip its label goes, in view radii.
constexpr double label_gap = 0.085;

render3d::Vec3 vec(const core::Vec3& v) { return {v[0], v[1], v[2]}; }

render3d::Mat3 mat(const core::Matrix3& R) {
    render3d::Mat3 m;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) m(r, c) = R[std::size_t(r)][std::size_t(c)];
    return m;
}

render3d::Vec3 unit_axis(int axis) {
    return {axis == 0 ? 1.0 : 0.0, axis == 1 ? 1.0 : 0.0, axis == 2 ? 1.0 : 0.0};
}

// The edges drawn: a flat plate (a zero edge of the equivalent box, I_i = I_j + I_k) gets
// a thickness of 3% of its largest edge so that it shows.
core::Vec3 drawn_size(const core::Solid& s) {
    const double largest = std::max({s.size[0], s.size[1], s.size[2]});
    core::Vec3 d = s.size;
    for (double& e : d) e = std::max(e, 0.03 * largest);
    return d;
}

// The colour of a part: metals for the T-handle, gold foil and dark cells for the
// spacecraft, a neutral tone for a box.
render3d::Material solid_material(const core::Solid& s) {
    render3d::Material m;
    m.specular = 0.35;
    if (s.name == "handle")
        m.color = render3d::rgba(0xa9b1ba);
    else if (s.name == "shaft")
        m.color = render3d::rgba(0xc9a24e);
    else if (s.name == "bus")
        m.color = render3d::rgba(0xd2ad52);
    else if (s.name.rfind("panel", 0) == 0) {
        m.color = render3d::rgba(0x2c4c86);
        m.specular = 0.6;
    } else
        m.color = render3d::rgba(0xc4bcae);
    return m;
}

render3d::Mesh solid_mesh(const core::Solid& s) {
    const core::Vec3 d = drawn_size(s);
    if (s.kind == core::SolidKind::cylinder) {
        const render3d::Mesh c = render3d::cylinder(s.radius, s.length, 40);
        const render3d::Mat3 r = render3d::rotation_between({0, 0, 1}, unit_axis(s.axis));
        return render3d::transformed(c, render3d::trs(vec(s.centre), r));
    }
    return render3d::transformed(render3d::box(vec(d)), render3d::translation(vec(s.centre)));
}

// The power of two at or below the largest half extent of the solids (the body's scale),
// and the solids divided by it: exact, so a body of the shipped sizes is drawn with the
// same bits in any power-of-two unit.
double body_unit(const std::vector<core::Solid>& solids) {
    double extent = 0;
    for (const core::Solid& s : solids)
        for (int i = 0; i < 3; ++i)
            extent =
                std::max(extent, std::abs(s.centre[std::size_t(i)]) + s.size[std::size_t(i)] / 2);
    return std::ldexp(1.0, std::ilogb(extent));
}

std::vector<core::Solid> in_unit(std::vector<core::Solid> solids, double unit) {
    for (core::Solid& s : solids) {
        for (double& c : s.centre) c /= unit;
        for (double& e : s.size) e /= unit;
        s.radius /= unit;
        s.length /= unit;
    }
    return solids;
}

}  // namespace

AttitudeSolution::AttitudeSolution(const AttitudeBody& b)
    : body(b),
      attitude(b.body.inertia, b.omega0),
      unit(body_unit(b.body.solids)),
      solids(in_unit(b.body.solids, unit)) {
    for (int i = 0; i < 3; ++i) {
        rank[std::size_t(i)] = attitude.body().axes()[std::size_t(i)].principal;
        axis_of_rank[std::size_t(rank[std::size_t(i)] - 1)] = i;
    }
    core::Vec3 half{};
    for (const core::Solid& s : solids) {
        const core::Vec3 d = drawn_size(s);
        double r2 = 0;
        bool holds_centre = true;
        for (int i = 0; i < 3; ++i) {
            const double c = std::abs(s.centre[std::size_t(i)]), h = c + d[std::size_t(i)] / 2;
            half[std::size_t(i)] = std::max(half[std::size_t(i)], h);
            r2 += h * h;
            holds_centre = holds_centre && c <= d[std::size_t(i)] / 2;
        }
        radius = std::max(radius, std::sqrt(r2));
        if (holds_centre) core_radius = std::max(core_radius, std::sqrt(r2));
    }
    // The arrows end just beyond the solids (a head's length), L beyond them all: what the
    // camera frames past the body is little, so the body fills its panel (docs/design.md §2).
    double longest = 0;
    for (int i = 0; i < 3; ++i) {
        arrow_length[std::size_t(i)] = half[std::size_t(i)] + 0.2 * radius;
        longest = std::max(longest, arrow_length[std::size_t(i)]);
    }
    L_length = longest + 0.15 * radius;
    view_radius = 1.1 * L_length;
    const auto& I = b.body.inertia;
    max_rate = std::sqrt(2 * attitude.body().E() / std::min({I[0], I[1], I[2]}));
}

render3d::Vec3 AttitudeSolution::tip(const core::Matrix3& R, int r) const {
    const int a = axis_of_rank[std::size_t(r - 1)];
    const double len = arrow_length[std::size_t(a)];
    return {R[0][std::size_t(a)] * len, R[1][std::size_t(a)] * len, R[2][std::size_t(a)] * len};
}

namespace {

// The points a view must show under R: the corners of every solid's box, the arrow tips,
// L's tip and where their labels go.
void drawn_points(const AttitudeSolution& s, const core::Matrix3& R,
                  std::vector<render3d::Vec3>& out) {
    const render3d::Mat3 m = mat(R);
    for (const core::Solid& solid : s.solids) {
        const core::Vec3 d = drawn_size(solid);
        for (int c = 0; c < 8; ++c) {
            const render3d::Vec3 corner{solid.centre[0] + ((c & 1) ? 0.5 : -0.5) * d[0],
                                        solid.centre[1] + ((c & 2) ? 0.5 : -0.5) * d[1],
                                        solid.centre[2] + ((c & 4) ? 0.5 : -0.5) * d[2]};
            out.push_back(m * corner);
        }
    }
    const double gap = label_gap * s.view_radius;
    for (int r = 1; r <= 3; ++r) {
        const render3d::Vec3 t = s.tip(R, r);
        out.push_back(t + render3d::normalize(t) * gap);
    }
    out.push_back({0, 0, s.L_length + gap});
}

}  // namespace

ViewSettings view_settings(const AttitudeSpec& spec, const render3d::Camera& camera) {
    return {spec.azimuth, spec.elevation, spec.trail, 1.0, camera};
}

render3d::Camera fit_camera(const AttitudeSolution& s, const ViewSettings& v,
                            const std::vector<core::Matrix3>& rotations,
                            const std::vector<render3d::Vec3>& trail) {
    std::vector<render3d::Vec3> points = trail;
    for (const core::Matrix3& r : rotations) drawn_points(s, r, points);
    return fit_orbit_camera(points, v.azimuth, v.elevation, v.aspect, s.view_radius);
}

render3d::Camera fit_camera(const AttitudeSolution& s, const ViewSettings& v, double span) {
    std::vector<double> t;
    for (int i = 0; i <= 96; ++i) t.push_back(span * i / 96);
    std::vector<core::Matrix3> R(t.size());
    s.attitude.rotations(t, R);
    return fit_camera(s, v, R, {});
}

std::vector<double> trail_times(const AttitudeSolution& s, double t_end) {
    const double turn = t_end * s.max_rate;
    const int n = std::clamp(int(std::ceil(turn / 0.06)) + 1, 2, 2000);
    std::vector<double> t(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) t[std::size_t(i)] = t_end * i / (n - 1);
    t.back() = t_end;
    return t;
}

std::vector<render3d::Vec3> tip_path(const AttitudeSolution& s, int rank,
                                     const std::vector<double>& times) {
    std::vector<core::Matrix3> R(times.size());
    s.attitude.rotations(times, R);
    std::vector<render3d::Vec3> path;
    path.reserve(times.size());
    for (const core::Matrix3& r : R) path.push_back(s.tip(r, rank));
    return path;
}

std::vector<render3d::Vec3> trail_to(const AttitudeSolution& s, int rank,
                                     const std::vector<double>& times,
                                     const std::vector<render3d::Vec3>& trail, double t,
                                     const core::Matrix3& R) {
    if (rank == 0) return {};
    std::vector<render3d::Vec3> out;
    for (std::size_t i = 0; i < times.size() && i < trail.size() && times[i] < t; ++i)
        out.push_back(trail[i]);
    out.push_back(s.tip(R, rank));
    return out;
}

OmegaCurve omega_curve(const AttitudeSolution& s, std::vector<double> t) {
    OmegaCurve c;
    c.t = std::move(t);
    for (double x : c.t) {
        const core::Vec3 w = s.attitude.body().omega(x);
        for (std::size_t a = 0; a < 3; ++a) c.omega[a].push_back(w[a]);
    }
    return c;
}

double largest_rate(const OmegaCurve& c) {
    double m = 0;
    for (const std::vector<double>& w : c.omega)
        for (double x : w) m = std::max(m, std::abs(x));
    return m;
}

namespace {

// The shape in prose: its YAML key, but "T-handle".
std::string shape_text(AttitudeShape s) {
    return s == AttitudeShape::t_handle ? "T-handle" : std::string(to_string(s));
}

std::string short_number(double v) {
    return plot::with_minus_signs(fmt::format("{:.4g}", std::abs(v) < 1e-12 ? 0.0 : v));
}

}  // namespace

std::string body_name(const AttitudeBody& b, int index) {
    return b.label.empty() ? fmt::format("Body {} ({})", index + 1, shape_text(b.shape)) : b.label;
}

std::string body_title(const AttitudeBody& b, int index, bool markup) {
    const std::string name = body_name(b, index);
    const std::string text = markup ? plot::escape_markup(name) : name;
    return fmt::format("{}{}{} = {}{}", text, markup ? "\n" : ", ",
                       markup ? plot::italic("T") : "T", short_number(b.T),
                       si_units(b) ? " s" : "");
}

std::string_view rank_role(int rank) {
    static constexpr std::string_view name[] = {"major", "intermediate", "minor"};
    return name[rank - 1];
}

std::string axis_name(int rank) { return fmt::format("axis {} ({})", rank, rank_role(rank)); }

bool si_units(const AttitudeBody& b) { return b.shape != AttitudeShape::moments; }

bool si_units(const AttitudeSpec& spec) {
    return std::all_of(spec.bodies.begin(), spec.bodies.end(),
                       [](const AttitudeBody& b) { return si_units(b); });
}

std::string unit_label(const std::string& quantity, const AttitudeSpec& spec,
                       std::string_view unit) {
    return si_units(spec) ? fmt::format("{} ({})", quantity, unit) : quantity;
}

render3d::Scene attitude_scene(const AttitudeSolution& s, const core::Matrix3& R,
                               const std::vector<render3d::Vec3>& trail, const ViewSettings& v,
                               const plot::Style& style) {
    return attitude_scene(s, s.solids, R, trail, v, style);
}

std::vector<core::Solid> in_view_units(const AttitudeSolution& s, std::vector<core::Solid> solids) {
    return in_unit(std::move(solids), s.unit);
}

render3d::Scene attitude_scene(const AttitudeSolution& s, const std::vector<core::Solid>& solids,
                               const core::Matrix3& R, const std::vector<render3d::Vec3>& trail,
                               const ViewSettings& v, const plot::Style& style) {
    render3d::Scene scene;
    scene.camera = v.camera;
    scene.background = render3d::transparent;
    scene.ambient = {0.3, 0.3, 0.3};
    const render3d::Mat4 place = render3d::affine(mat(R));
    for (const core::Solid& solid : solids)
        scene.add(solid_mesh(solid), place, solid_material(solid));
    const double vr = s.view_radius;
    render3d::ArrowStyle axis_style{0.016 * vr, 0.042 * vr, 0.13 * vr, 32};
    for (int r = 1; r <= 3; ++r) {
        render3d::Material m;
        m.color = rgba(rank_colour(r, style));
        m.specular = 0.3;
        scene.add(render3d::arrow({0, 0, 0}, s.tip(R, r), axis_style), {}, m);
    }
    render3d::ArrowStyle L_style{0.011 * vr, 0.036 * vr, 0.12 * vr, 32};
    render3d::Material Lm;
    Lm.color = rgba(style.text);
    Lm.specular = 0.2;
    scene.add(render3d::arrow({0, 0, 0}, {0, 0, s.L_length}, L_style), {}, Lm);
    // A tip that stays put (a steady spin) leaves no trail.
    const bool moves = std::any_of(trail.begin(), trail.end(), [&](const render3d::Vec3& p) {
        return render3d::length(p - trail.front()) > 1e-6 * vr;
    });
    if (v.trail > 0 && trail.size() >= 2 && moves) {
        // Faint: the axis colour mixed 35:65 with white, opaque (a translucent tube of
        // many overlapping loops cost most of an animation frame's rendering).
        const plot::Color c = rank_colour(v.trail, style);
        render3d::Material m;
        m.color = {0.35 * c.r + 0.65, 0.35 * c.g + 0.65, 0.35 * c.b + 0.65, 1};
        m.specular = 0;
        scene.add(render3d::tube(trail, 0.006 * vr, 6, true), {}, m);
    }
    return scene;
}

namespace {

using Pixel = std::pair<double, double>;  // of the W x H reference image

// Places labels one at a time, each at the first of its candidate positions inside the
// view, off L's shaft (but L's own), off the solids about the centre and clear of every
// label placed; a label without such a position is left out.
struct LabelPlacer {
    LabelPlacer(const AttitudeSolution& s, const ViewSettings& v)
        : view(v), W(H * v.aspect), centre(at({0, 0, 0})), top(at({0, 0, s.L_length})) {
        // The solids about the centre, as a disc on screen (the largest image of
        // core_radius along the inertial axes): an axis label pointing at the camera
        // would land on them.
        for (const render3d::Vec3& e : {render3d::Vec3{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}) {
            const auto p = at(e * s.core_radius);
            core = std::max(core, std::hypot(p.first - centre.first, p.second - centre.second));
        }
    }

    Pixel at(render3d::Vec3 p) const {
        const render3d::ImagePoint i = render3d::project(view.camera, int(W), int(H), p);
        return {i.x, i.y};
    }

    void place(const std::vector<Pixel>& candidates, std::string markup, plot::Color colour) {
        for (const auto& [x, y] : candidates) {
            if (x < 0.05 * W || x > 0.95 * W || y < 0.05 * H || y > 0.95 * H) continue;
            if (on_core(x, y)) continue;
            if (!placed.empty() && on_L(x, y)) continue;  // the first label is L's own
            if (!clear_of_placed(x, y)) continue;
            placed.emplace_back(x, y);
            labels.push_back({std::move(markup), colour, x / W, 1 - y / H});
            return;
        }
    }

    // L's shaft, vertical on screen: an axis label is kept off it.
    bool on_L(double x, double y) const {
        return std::abs(x - centre.first) < 0.045 * W && y > top.second - 0.03 * H &&
               y < centre.second;
    }
    bool on_core(double x, double y) const {
        return std::hypot(x - centre.first, y - centre.second) < core + 0.02 * H;
    }
    // A box, as labels are: two clash when close both across and up (at a filmstrip's size
    // a digit is about 0.045 H wide and 0.08 H tall; a circle of 0.08 H let 'L' and '2'
    // overlap one above the other's corner).
    bool clear_of_placed(double x, double y) const {
        return std::none_of(placed.begin(), placed.end(), [&](const Pixel& p) {
            return std::abs(p.first - x) < 0.075 * H && std::abs(p.second - y) < 0.11 * H;
        });
    }

    const ViewSettings& view;
    const double H = 1000, W;
    const Pixel centre, top;  // of the body's centre and L's tip
    double core = 0;          // the radius of the solids' disc about the centre
    std::vector<Pixel> placed;
    std::vector<ViewLabel> labels;
};

// The candidates of axis `r`'s label: beyond its tip, beside the tip (then farther across,
// clear of a label just beside it, before above and below, which lie on an arrow upright
// on screen), and past the core along the arrow's image (for an
// arrow seen nearly end on).
std::vector<Pixel> axis_label_candidates(const LabelPlacer& p, const AttitudeSolution& s,
                                         const core::Matrix3& R, int r) {
    const double H = p.H, gap = label_gap * s.view_radius, step = 0.07 * H;
    const render3d::Vec3 t = s.tip(R, r);
    const auto beyond = p.at(t + render3d::normalize(t) * gap), tip = p.at(t);
    const Pixel& centre = p.centre;
    double dx = tip.first - centre.first, dy = tip.second - centre.second;
    const double n = std::hypot(dx, dy);
    dx = n > 1e-9 ? dx / n : 1;
    dy = n > 1e-9 ? dy / n : 0;
    const double out_of_core = p.core + 0.06 * H;
    return {beyond,
            {tip.first + step, tip.second},
            {tip.first - step, tip.second},
            {tip.first + 1.6 * step, tip.second},
            {tip.first - 1.6 * step, tip.second},
            {tip.first, tip.second - step},
            {tip.first, tip.second + step},
            {centre.first + dx * out_of_core, centre.second + dy * out_of_core},
            {centre.first + out_of_core, centre.second},
            {centre.first - out_of_core, centre.second}};
}

}  // namespace

std::vector<ViewLabel> view_labels(const AttitudeSolution& s, const core::Matrix3& R,
                                   const ViewSettings& v, const plot::Style& style) {
    LabelPlacer placer(s, v);
    const double step = 0.07 * placer.H;
    // L beside its arrow head, right or left of it.
    const auto head = placer.at({0, 0, s.L_length - 0.06 * s.view_radius});
    placer.place({{head.first + step * 0.75, head.second}, {head.first - step * 0.75, head.second}},
                 "<b><i>L</i></b>", style.text);
    for (int r = 1; r <= 3; ++r)
        placer.place(axis_label_candidates(placer, s, R, r), fmt::format("<b>{}</b>", r),
                     rank_colour(r, style));
    return std::move(placer.labels);
}

}  // namespace quartic::report::detail
