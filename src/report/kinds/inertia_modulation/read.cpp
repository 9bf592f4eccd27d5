// SPDX-License-Identifier: BSD-3-Clause
// kind: inertia_modulation: rows of bodies whose masses move on a schedule, read and
// checked against the family's geometry and the schedule's order (templates/SCHEMA.md).
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"
#include "report/kinds/inertia_modulation/spec.hpp"

namespace quartic::report {

core::ShapeSchedule ModulationRow::shape() const {
    const core::BodyFamily f = core::BodyFamily::appendage(sweep, moments, axis, mass, hub_radius,
                                                           core::SpinHold::omega, omega);
    return core::ShapeSchedule(f, schedule);
}

namespace detail {

namespace {

const std::vector<std::string> sweep_names{"moving_mass", "rods", "tip_masses"};
const std::vector<std::string> ramp_names{"linear", "smoothstep", "cosine"};

core::Sweep sweep_of(const std::string& name) {
    if (name == "rods") return core::Sweep::rod_pair;
    if (name == "tip_masses") return core::Sweep::tip_mass_pair;
    return core::Sweep::moving_mass;
}

core::Ramp ramp_of(const std::string& name) {
    if (name == "linear") return core::Ramp::linear;
    if (name == "cosine") return core::Ramp::cosine;
    return core::Ramp::smoothstep;
}

std::optional<core::Deployment> read_segment(const YamlNode& item, const std::string& owner,
                                             Diagnostics& diag) {
    MapReader r(item, diag, owner);
    for (const char* key : {"t0", "t1", "p0", "p1", "ramp"}) r.allow(key);
    if (!r.reject_unknown("a segment")) return std::nullopt;
    core::Deployment d;
    const auto t0 = r.required_number("t0", Bounds::closed(0, 1e6));
    const auto t1 = r.required_number("t1", Bounds::closed(0, 1e6));
    const auto p0 = r.required_number("p0", Bounds::closed(0, 1e6));
    const auto p1 = r.required_number("p1", Bounds::closed(0, 1e6));
    if (r.has("ramp")) {
        const auto ramp = read_choice(r, "ramp", ramp_names, false);
        if (!ramp) return std::nullopt;
        d.ramp = ramp_of(*ramp);
    }
    if (!t0 || !t1 || !p0 || !p1) return std::nullopt;
    if (!(*t1 > *t0)) {
        diag.error(r.field("t1")->at, fmt::format("expected {} to be after t0 = {}, got {}",
                                                  r.subject("t1"), *t0, *t1));
        return std::nullopt;
    }
    d.t0 = *t0;
    d.t1 = *t1;
    d.p0 = *p0;
    d.p1 = *p1;
    return d;
}

// The schedule the core accepts: in order, no overlap, no jump, inside the geometry; no
// three equal moments at a segment's end (ω then has no taxonomy), and time after it.
bool check_row(MapReader& r, ModulationRow& row) {
    const Position at = r.field("schedule")->at;
    try {
        const core::ShapeSchedule s = row.shape();
        for (const core::Deployment& d : row.schedule)
            for (double t : {d.t0, d.t1}) {
                const core::Vec3 I = s.moments(t);
                if (I[0] == I[1] && I[1] == I[2])
                    throw core::DomainError(fmt::format(
                        "three equal moments {} at t = {} (a sphere: every axis principal)", I[0],
                        t));
            }
    } catch (const core::DomainError& e) {
        r.diagnostics().error(at, fmt::format("expected {} to be a schedule the body can follow, "
                                              "got {}",
                                              r.subject("schedule"), e.what()));
        return false;
    }
    if (!(row.t_end > row.schedule.back().t1)) {
        r.diagnostics().error(r.field("t_end")->at,
                              fmt::format("expected {} to be after the last segment's t1 = {} "
                                          "(the torque-free motion after it is checked), got {}",
                                          r.subject("t_end"), row.schedule.back().t1, row.t_end));
        return false;
    }
    return true;
}

// view_times: three increasing instants within [0, t_end].
bool read_view_times(MapReader& r, ModulationRow& row) {
    const auto f = r.field("view_times");
    if (!f) return true;
    const auto v = read_numbers(*f, {"t_a", "t_b", "t_c"}, Bounds::closed(0, row.t_end), true,
                                r.diagnostics());
    if (!v) return false;
    row.view_times = *v;
    return true;
}

bool read_geometry(MapReader& r, ModulationRow& row) {
    const auto name = read_choice(r, "sweep", sweep_names, true);
    r.required("moments", "a list of 3 positive numbers [I1, I2, I3]");
    const auto I = read_moments(r, "moments", false);
    const auto axis = r.required("axis", "1, 2 or 3");
    row.axis = static_cast<int>(r.integer("axis", 0, Bounds::closed(1, 3)));
    const auto mass = r.required_number("mass", Bounds::above_up_to(0, 1e12));
    row.hub_radius = r.number("hub_radius", 0.0, Bounds::closed(0, 1e12));
    r.required("omega", "a list of 3 numbers [w1, w2, w3]");
    const auto w = read_vec3(r, "omega", {"w1", "w2", "w3"}, Bounds::closed(-1e6, 1e6));
    if (!name || !I || !axis || row.axis == 0 || !mass || !w) return false;
    if ((*w)[0] == 0 && (*w)[1] == 0 && (*w)[2] == 0) {
        r.diagnostics().error(r.field("omega")->at,
                              fmt::format("expected {} to be nonzero, got [0, 0, 0] (a body at "
                                          "rest)",
                                          r.subject("omega")));
        return false;
    }
    row.sweep = sweep_of(*name);
    row.moments = *I;
    row.mass = *mass;
    row.omega = *w;
    return true;
}

std::optional<ModulationRow> read_row(const YamlNode& item, const std::string& owner,
                                      Diagnostics& diag) {
    MapReader r(item, diag, owner);
    for (const char* key : {"label", "sweep", "moments", "axis", "mass", "hub_radius", "omega",
                            "schedule", "t_end", "view_times"})
        r.allow(key);
    if (!r.reject_unknown("a row")) return std::nullopt;
    ModulationRow row;
    row.position = item.position;
    row.label = r.text("label", "");
    const bool geometry = read_geometry(r, row);
    row.schedule = read_items<core::Deployment>(r, "schedule", "segment", 1, 8,
                                                "{t0: 2, t1: 6, p0: 0, p1: 1}", true, read_segment);
    const auto t_end = r.required_number("t_end", Bounds::above_up_to(0, 1e6));
    if (!geometry || row.schedule.empty() || !t_end || !diag.empty()) return std::nullopt;
    row.t_end = *t_end;
    if (!check_row(r, row) || !read_view_times(r, row)) return std::nullopt;
    return row;
}

}  // namespace

}  // namespace detail

const KeyTable<InertiaModulationSpec>& InertiaModulationSpec::keys() {
    using S = InertiaModulationSpec;
    static const KeyTable<S> table{
        {"rows", {}, Bounds::any(), "1 to 4 bodies, below", "list of rows", "(required)"},
        {"samples", &S::samples, Bounds::closed(101, 20001),
         "samples of each row over [0, t_end], besides every t0 and t1"},
        {"dt", &S::dt, Bounds::closed(0, 0.1),
         "the RK4 step; 0: half the torque-free default step of the start and of each "
         "segment's end shape"},
        {"separatrix_tolerance", &S::separatrix_tolerance, Bounds::closed(0, 1e-3),
         "a sample is on the separatrix when \\|δ\\| is at most this"},
        {"flip_level", &S::flip_level, Bounds::closed(0.05, 0.99),
         "a flip is a sign change of L_mid = I_mid ω_mid between extremes of \\|L_mid\\|/\\|L\\| "
         "at least this; default 1/√2, the intermediate axis within 45° of ±L"},
        {"filmstrip", &S::filmstrip, Bounds::any(),
         "a row of three 3D views of the body under each row's panels, its masses at their "
         "positions"},
        {"animation",
         {},
         Bounds::any(),
         "`gif`, `mp4`, both or none: NAME.gif, NAME.mp4 beside the figure, each frame per row "
         "the 3D body and ω(t) traced up to that time over [0, t_end]",
         "list of formats",
         "`[]`"},
        {"animation_frames", &S::animation_frames, Bounds::closed(2, 2000),
         "frames of each animation"},
        {"animation_fps", &S::animation_fps, Bounds::closed(1, 60), "frames per second"},
        {"animation_width", &S::animation_width, Bounds::closed(64, 3840), "pixels; even for mp4"},
        {"animation_height", &S::animation_height, Bounds::closed(64, 2160),
         "pixels; even for mp4"},
    };
    return table;
}

void read_spec(MapReader& top, InertiaModulationSpec& spec) {
    spec.rows = detail::read_items<ModulationRow>(top, "rows", "row", 1, 4,
                                                  "{sweep: tip_masses, moments: [5, 4, 2], ...}",
                                                  true, detail::read_row);
    spec.animation = detail::read_animation_formats(top);
    read_keys(top, InertiaModulationSpec::keys(), spec);
    detail::check_animation_sides(top, animation(spec));
}

std::vector<double> view_times_of(const ModulationRow& row) {
    if (!row.view_times.empty()) return row.view_times;
    const double t0 = row.schedule.front().t0, t1 = row.schedule.back().t1;
    return {t0 / 2, (t0 + t1) / 2, (t1 + row.t_end) / 2};
}

double row_step(const InertiaModulationSpec& spec, const ModulationRow& row) {
    if (spec.dt > 0) return spec.dt;
    const core::ShapeSchedule s = row.shape();
    double dt = core::default_rk4_step(s.moments(0), row.omega);
    // The end shapes at the same |L| along each axis: a bound on the fastest local rate.
    for (const core::Deployment& d : row.schedule) {
        const core::Vec3 I0 = s.moments(0), I = s.moments(d.t1);
        core::Vec3 w{};
        for (int i = 0; i < 3; ++i) w[i] = row.omega[i] * I0[i] / I[i];
        dt = std::min(dt, core::default_rk4_step(I, w));
        dt = std::min(dt, (d.t1 - d.t0) / 64);
    }
    return dt / 2;
}

// Each row's RK4 steps, and its flip timing after each segment (every step kept: 6); the
// filmstrip's views; the animation's frames at their pixel size.
Work work(const InertiaModulationSpec& spec, const FigureSettings&) {
    Work w;
    if (spec.filmstrip) {
        const int n = int(spec.rows.size());
        w.views = {n * views_per_row, 2 * n, views_per_row, 1, {"rows", "filmstrip"}};
    }
    if (!spec.animation.empty()) {
        w.frame_pixels = {
            double(spec.animation_frames) * spec.animation_width * spec.animation_height,
            {"animation_frames", "animation_width", "animation_height"}};
        // As the attitude kind's: a 3D view per row beside its ω panel.
        w.memory_bytes = {row_views_animation_bytes(int(spec.rows.size()), spec.animation_width,
                                                    spec.animation_height, spec.animation),
                          {"animation_width", "animation_height", "animation"}};
        w.animation_frames = spec.animation_frames;
    }
    double steps = 0;
    for (const ModulationRow& row : spec.rows) {
        const double dt = row_step(spec, row);
        steps += row.t_end / dt * 7;
    }
    w.rk4_steps.value = steps;
    w.rk4_steps.keys = {"dt", "rows"};
    return w;
}

}  // namespace quartic::report
