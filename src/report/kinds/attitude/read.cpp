// SPDX-License-Identifier: BSD-3-Clause
// kind: attitude, read and checked against the shapes and the physics of the torque-free
// body (templates/SCHEMA.md).
#include "report/kinds/attitude/spec.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/attitude.hpp"
#include "core/error.hpp"
#include "core/rigid_body.hpp"

namespace quartic::report {

std::string_view to_string(AttitudeShape s) {
    switch (s) {
    case AttitudeShape::moments: return "moments";
    case AttitudeShape::box: return "box";
    case AttitudeShape::t_handle: return "t_handle";
    case AttitudeShape::spacecraft: return "spacecraft";
    }
    return "moments";
}

std::string_view to_string(AttitudeArrangement a) {
    return a == AttitudeArrangement::rows ? "rows" : "columns";
}

namespace detail {
namespace {

const Bounds positive = Bounds::above(0);

// A mapping under `key` of r, or nullptr after reporting what it should be.
const YamlNode* mapping_at(MapReader& r, std::string_view key, std::string_view example) {
    const auto f = r.field(key);
    if (!f) return nullptr;
    if (!f->node->is_mapping()) {
        r.diagnostics().error(f->at, fmt::format("expected {} to be a mapping such as {}, got {}",
                                                 f->subject, example, describe(*f->node)));
        return nullptr;
    }
    return f->node;
}

// {mass, radius, length}, each above 0.
std::optional<core::CylinderSpec> read_cylinder(const YamlNode& node, const std::string& owner,
                                                Diagnostics& diag) {
    MapReader r(node, diag, owner);
    const auto m = r.required_number("mass", positive);
    const auto radius = r.required_number("radius", positive);
    const auto length = r.required_number("length", positive);
    if (!r.reject_unknown("a cylinder {mass, radius, length}") || !m || !radius || !length)
        return std::nullopt;
    return core::CylinderSpec{*m, *radius, *length};
}

// The bare moments: the body drawn is the uniform box of unit mass with these moments,
// I_i = (e_j² + e_k²)/12, so e_i² = 6 (I_j + I_k - I_i). Moments with I_i > I_j + I_k
// belong to no body (the triangle inequality of any mass distribution) and are refused.
bool read_moments_body(MapReader& r, AttitudeBody& b) {
    const auto I = read_moments(r, "moments", false);
    if (!I) return false;
    core::Vec3 edge{};
    for (int i = 0; i < 3; ++i) {
        // read_moments refused a body beyond the triangle inequality; within its rounding
        // the edge is 0 (a plate).
        const double others = (*I)[(i + 1) % 3] + (*I)[(i + 2) % 3];
        edge[i] = std::sqrt(6 * std::max(others - (*I)[i], 0.0));
    }
    b.shape = AttitudeShape::moments;
    b.body.inertia = *I;
    b.body.mass = 1;
    b.body.solids = {core::Solid{"equivalent box", core::SolidKind::box, 1, {0, 0, 0}, edge}};
    return true;
}

bool read_box(MapReader& r, AttitudeBody& b) {
    const auto e = read_vec3(r, "box", {"a", "b", "c"}, positive);
    const auto m = r.required_number("mass", positive);
    if (!e || !m) return false;
    b.shape = AttitudeShape::box;
    b.box = *e;
    b.mass = *m;
    b.body = core::box_body(*m, (*e)[0], (*e)[1], (*e)[2]);
    return true;
}

bool read_t_handle(MapReader& r, AttitudeBody& b) {
    const YamlNode* node = mapping_at(r, "t_handle", "{handle: {...}, shaft: {...}}");
    if (!node) return false;
    MapReader t(*node, r.diagnostics(), "the T-handle");
    const char* example = "{mass: 0.1, radius: 0.01, length: 0.1}";
    t.required("handle", "a cylinder {mass, radius, length}");
    t.required("shaft", "a cylinder {mass, radius, length}");
    const YamlNode* h = mapping_at(t, "handle", example);
    const YamlNode* s = mapping_at(t, "shaft", example);
    const auto handle = h ? read_cylinder(*h, "the handle", r.diagnostics()) : std::nullopt;
    const auto shaft = s ? read_cylinder(*s, "the shaft", r.diagnostics()) : std::nullopt;
    if (!t.reject_unknown("a T-handle") || !handle || !shaft) return false;
    b.shape = AttitudeShape::t_handle;
    b.handle = *handle;
    b.shaft = *shaft;
    b.body = core::t_handle(*handle, *shaft);
    return true;
}

bool read_spacecraft(MapReader& r, AttitudeBody& b) {
    const YamlNode* node = mapping_at(r, "spacecraft", "{bus: {...}, panels: {...}}");
    if (!node) return false;
    MapReader sc(*node, r.diagnostics(), "the spacecraft");
    sc.required("bus", "a mapping {mass, size}");
    sc.required("panels", "a mapping {mass, width, length, thickness, offset}");
    const YamlNode* bus_node = mapping_at(sc, "bus", "{mass: 500, size: [1.2, 1.5, 1.8]}");
    const YamlNode* panel_node =
        mapping_at(sc, "panels", "{mass: 20, width: 1, length: 4, thickness: 0.03, offset: 3}");
    bool ok = sc.reject_unknown("a spacecraft {bus, panels}") && bus_node && panel_node;
    core::BoxSpec bus;
    core::PanelSpec panels;
    if (bus_node) {
        MapReader br(*bus_node, r.diagnostics(), "the bus");
        const auto m = br.required_number("mass", positive);
        br.required("size", "a list of 3 numbers [x, y, z]");
        const auto size = read_vec3(br, "size", {"x", "y", "z"}, positive);
        ok = br.reject_unknown("a bus {mass, size}") && m && size && ok;
        if (m && size) bus = {*m, *size};
    }
    if (panel_node) {
        MapReader pr(*panel_node, r.diagnostics(), "the panels");
        const auto m = pr.required_number("mass", positive);
        const auto w = pr.required_number("width", positive);
        const auto l = pr.required_number("length", positive);
        const auto th = pr.required_number("thickness", positive);
        const auto off = pr.required_number("offset", positive);
        const long axis = pr.integer("axis", 2, Bounds::closed(1, 3));
        ok = pr.reject_unknown("the panels {mass, width, length, thickness, offset, axis}") && m &&
             w && l && th && off && ok;
        if (m && w && l && th && off) panels = {*m, *w, *l, *th, *off, int(axis) - 1};
    }
    if (!ok) return false;
    b.shape = AttitudeShape::spacecraft;
    b.bus = bus;
    b.panels = panels;
    b.body = core::spacecraft_body(bus, panels);
    return true;
}

// The invariants the JSON gives (E, |L|, C1, C3 in the user's units) must be doubles, as
// `params` and `spacecraft` require of theirs: ω = 1e200 has E = ½ Σ I ω² beyond them.
bool body_in_doubles(const core::TorqueFreeAttitude& a, const AttitudeBody& b,
                     const std::string& owner, Diagnostics& diag) {
    const core::TorqueFreeBody& body = a.body();
    const double L = a.angular_momentum();
    if (std::isfinite(body.E()) && std::isfinite(L) && std::isfinite(body.C1()) &&
        std::isfinite(body.C3()) && body.E() > 0 && L > 0)
        return true;
    diag.error(b.position,
               fmt::format("expected {} to have its energy ½ Σ I ω², |L| and the invariants "
                           "C1, C3 within the doubles, got ω(0) = [{}] for the moments [{}], "
                           "for which they overflow or underflow (scale ω or the moments)",
                           owner, fmt::join(b.omega0, ", "), fmt::join(b.body.inertia, ", ")));
    return false;
}

// The motion must have a period (the filmstrip spans periods of it); the symmetric top
// has one (its regular precession, drawn exactly), the separatrix and a constant ω not.
bool check_periodic(AttitudeBody& b, const std::string& owner, Diagnostics& diag) {
    try {
        const core::TorqueFreeAttitude a(b.body.inertia, b.omega0);
        b.T = a.body().T();
        b.branch = a.body().branch();
        b.symmetric_top = a.body().symmetric_axis() >= 0;
        if (!body_in_doubles(a, b, owner, diag)) return false;
    } catch (const core::DomainError& e) {
        diag.error(b.position,
                   fmt::format("expected {} to be a torque-free body the core can solve, got {}",
                               owner, e.what()));
        return false;
    }
    if (std::isfinite(b.T) && b.T > 0) return true;
    const auto& I = b.body.inertia;
    const bool constant = (I[0] == I[1] && I[1] == I[2]) || b.symmetric_top;
    diag.error(b.position,
               fmt::format("expected {} to have a period (the filmstrip spans periods of it), got "
                           "{}",
                           owner,
                           constant ? "a constant ω (a spin about a symmetry axis, or three "
                                      "equal moments)"
                                    : "the Dzhanibekov separatrix C1 = C3 (E = L²/(2 I2)), whose "
                                      "period is infinite: move ω(0) off it"));
    return false;
}

std::optional<AttitudeBody> read_body(const YamlNode& item, const std::string& owner,
                                      Diagnostics& diag) {
    MapReader r(item, diag, owner);
    for (const char* key : {"label", "moments", "box", "mass", "t_handle", "spacecraft", "omega"})
        r.allow(key);
    if (!r.reject_unknown("an attitude body")) return std::nullopt;
    AttitudeBody b;
    b.label = r.text("label", "");
    b.position = item.position;
    std::vector<std::string> given;
    for (const char* key : {"moments", "box", "t_handle", "spacecraft"})
        if (r.has(key)) given.emplace_back(key);
    if (given.size() != 1) {
        diag.error(
            item.position,
            fmt::format("expected exactly one of moments, box, t_handle, spacecraft in "
                        "{}, got {}",
                        owner, given.empty() ? "none" : fmt::format("{}", fmt::join(given, ", "))));
        return std::nullopt;
    }
    if (r.has("mass") && given[0] != "box") {
        diag.error(r.key_position("mass"),
                   fmt::format("expected 'mass' in {} only with box (moments need no mass, "
                               "t_handle and spacecraft give one per part), got it with {}",
                               owner, given[0]));
        return std::nullopt;
    }
    r.required("omega", "a list of 3 numbers [w1, w2, w3]");
    const auto w = read_vec3(r, "omega", {"w1", "w2", "w3"}, Bounds::any());
    bool ok = false;
    try {
        ok = given[0] == "moments"    ? read_moments_body(r, b)
             : given[0] == "box"      ? read_box(r, b)
             : given[0] == "t_handle" ? read_t_handle(r, b)
                                      : read_spacecraft(r, b);
    } catch (const core::DomainError& e) {
        // What the shape's geometry refuses beyond single values (a shaft wider than the
        // handle is long, panels inside the bus).
        diag.error(r.key_position(given[0]),
                   fmt::format("expected {} to be a shape the core can build, got {}",
                               r.subject(given[0]), e.what()));
        return std::nullopt;
    }
    if (!ok || !w) return std::nullopt;
    if ((*w)[0] == 0 && (*w)[1] == 0 && (*w)[2] == 0) {
        diag.error(r.field("omega")->at,
                   fmt::format("expected {} to be a nonzero angular velocity, got [0, 0, 0] (a "
                               "body at rest)",
                               r.subject("omega")));
        return std::nullopt;
    }
    b.omega0 = *w;
    if (!check_periodic(b, owner, diag)) return std::nullopt;
    return b;
}

}  // namespace
}  // namespace detail

const KeyTable<AttitudeSpec>& AttitudeSpec::keys() {
    using S = AttitudeSpec;
    static const KeyTable<S> table{
        {"bodies", {}, Bounds::any(), "1 to 3 bodies, forms below", "list of bodies", "(required)"},
        {"frames", &S::frames, Bounds::closed(2, 16),
         "3D panels per body, at the middles of equal steps of the span: t = (i + ½) span / "
         "frames"},
        {"periods", &S::periods, Bounds::above_up_to(0, 20),
         "the span of the filmstrip and of the ω row, in periods T of each body"},
        {"trail", &S::trail, Bounds::closed(0, 3),
         "the principal axis (1 major, 2 intermediate, 3 minor) whose tip leaves a faint "
         "trail from t = 0 to each panel's time; 0: none"},
        {"omega_row", &S::omega_row, Bounds::any(),
         "a row of ω1, ω2, ω3(t) under each filmstrip, the span cut into one piece per panel, "
         "a marker at each panel's time"},
        {"samples", &S::samples, detail::samples_bounds, "points of the ω lines per body"},
        {"arrangement",
         {},
         Bounds::any(),
         "`rows` (each body's panels in a row, bodies one under another) or `columns` "
         "(bodies side by side)",
         "text",
         "`rows`"},
        {"azimuth", &S::azimuth, Bounds::closed(-360, 360),
         "the camera's angle about L, in degrees from the inertial X axis (the line of nodes "
         "at t = 0)"},
        {"elevation", &S::elevation, Bounds::closed(-80, 80),
         "the camera's angle above the plane normal to L, in degrees (L points up on screen)"},
        {"dt",
         &S::dt,
         detail::dt_bounds,
         "the RK4 step of the reference attitude",
         {},
         "the core's choice"},
        {"animation",
         {},
         Bounds::any(),
         "`gif`, `mp4`, both or none: NAME.gif, NAME.mp4 beside the figure, each frame the 3D "
         "bodies on the left and ω(t) traced up to that time on the right, the time t = … T "
         "as its title and the legend inside it, below the curves",
         "list of formats",
         "`[]`"},
        {"animation_frames", &S::animation_frames, Bounds::closed(2, 2000),
         "frames of each animation"},
        {"animation_fps", &S::animation_fps, Bounds::closed(1, 60), "frames per second"},
        {"animation_width", &S::animation_width, Bounds::closed(64, 3840), "pixels; even for mp4"},
        {"animation_height", &S::animation_height, Bounds::closed(64, 2160),
         "pixels; even for mp4"},
        {"animation_periods", &S::animation_periods, Bounds::above_up_to(0, 20),
         "the span of the animations, in periods T of each body"},
    };
    return table;
}

void read_spec(MapReader& top, AttitudeSpec& spec) {
    // read_items would say "bodys": the count is checked here first.
    if (const auto f = top.field("bodies"); f && f->node->is_sequence()) {
        const std::size_t n = f->node->items.size();
        if (n < 1 || n > 3) {
            top.diagnostics().error(f->at, fmt::format("expected 'bodies' to be a list of 1 to 3 "
                                                       "bodies, got a list of {} items",
                                                       n));
            read_keys(top, AttitudeSpec::keys(), spec);
            return;
        }
    }
    spec.bodies = detail::read_items<AttitudeBody>(top, "bodies", "body", 1, 3,
                                                   "{moments: [3, 2, 1], omega: [1, 0.1, 0.1]}",
                                                   true, detail::read_body);
    if (const auto a = detail::read_choice(top, "arrangement", {"rows", "columns"}, false))
        spec.arrangement = *a == "rows" ? AttitudeArrangement::rows : AttitudeArrangement::columns;
    spec.animation = detail::read_animation_formats(top);
    read_keys(top, AttitudeSpec::keys(), spec);
    detail::check_animation_sides(top, animation(spec));
}

FilmstripGrid filmstrip_grid(const AttitudeSpec& spec) {
    const int nb = int(spec.bodies.size()), rows_per = spec.omega_row ? 2 : 1;
    if (spec.arrangement == AttitudeArrangement::rows)
        return {nb * rows_per, spec.frames, rows_per};
    return {rows_per, nb * spec.frames, rows_per};
}

// Per body, RK4 of ω and the quaternion together (two steps' worth) over `periods` at
// `dt` or the core's step; the animations' frames at their pixel size (a row per body,
// its view beside the ω panel: animation.cpp).
Work work(const AttitudeSpec& spec, const FigureSettings&) {
    Work w;
    for (const AttitudeBody& b : spec.bodies) {
        const double dt = spec.dt.value_or(
            core::default_attitude_step(b.body.inertia, b.omega0, b.T, spec.periods * b.T));
        w.rk4_steps.value += 2 * spec.periods * b.T / dt;
        w.text_code_points.value += code_points(b.label);
    }
    w.rk4_steps.keys = {"periods", "dt", "bodies"};
    w.text_code_points.keys = {"bodies"};
    const FilmstripGrid grid = filmstrip_grid(spec);
    w.views.count = int(spec.bodies.size()) * spec.frames;
    w.views.rows = grid.rows;
    w.views.cols = grid.cols;
    w.views.keys = {"frames", "bodies", "arrangement", "omega_row"};
    if (spec.animation.empty()) return w;
    w.frame_pixels = {double(spec.animation_frames) * spec.animation_width * spec.animation_height,
                      {"animation_frames", "animation_width", "animation_height"}};
    w.memory_bytes = {row_views_animation_bytes(int(spec.bodies.size()), spec.animation_width,
                                                spec.animation_height, spec.animation),
                      {"animation_width", "animation_height", "animation"}};
    w.animation_frames = spec.animation_frames;
    return w;
}

}  // namespace quartic::report
