// SPDX-License-Identifier: BSD-3-Clause
// kind: resonance: a torque-free body, the loads it puts on a structural mode and the
// sweep of the mode frequency, read and checked (templates/SCHEMA.md); the cost of the
// RK4 references, whose transients must decay within the budget (docs/design.md §3,
// "Costs").
#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/error.hpp"
#include "report/experiment.hpp"
#include "report/kinds/resonance/spec.hpp"

namespace quartic::report {

namespace detail {

namespace {

// The names of core::to_string, in the order of core::all_drives.
const std::vector<std::string>& drive_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> v;
        for (core::Drive d : core::all_drives) v.emplace_back(core::to_string(d));
        return v;
    }();
    return names;
}

// axes: `count` body axes 1, 2, 3 (centrifugal: two, equal allowed).
bool read_drive_axes(MapReader& r, ResonanceDrive& d) {
    const std::size_t count = std::size_t(core::axis_count(d.load.drive));
    const auto f = r.required("axes", count == 1 ? "[a]" : "[a, b]");
    if (!f) return false;
    const YamlNode* bad = f->node;  // the node the message names
    if (f->node->is_sequence() && f->node->items.size() == count) {
        std::size_t i = 0;
        for (; i < count; ++i) {
            const auto v = number_value(f->node->items[i]);
            if (!v || !(*v == 1 || *v == 2 || *v == 3)) break;
            d.load.axes[i] = int(*v);
        }
        if (i == count) {
            if (count == 1) d.load.axes[1] = d.load.axes[0];
            return true;
        }
        bad = &f->node->items[i];
    }
    r.diagnostics().error(
        bad == f->node ? f->at : bad->position,
        fmt::format("expected {} to be a list of {} body axes 1, 2 or 3 ({}), got {}", f->subject,
                    count, count == 1 ? "the rate ω_a read" : "ω_a ω_b; a = b is ω_a²",
                    describe(*bad)));
    return false;
}

std::optional<ResonanceDrive> read_drive(const YamlNode& item, const std::string& owner,
                                         Diagnostics& diag) {
    MapReader r(item, diag, owner);
    for (const char* key : {"drive", "axes", "zeta"}) r.allow(key);
    if (!r.reject_unknown("a drive")) return std::nullopt;
    ResonanceDrive d;
    d.position = item.position;
    const auto name = read_choice(r, "drive", drive_names(), true);
    if (!name) return std::nullopt;
    const auto at = std::find(drive_names().begin(), drive_names().end(), *name);
    d.load.drive = core::all_drives[std::size_t(at - drive_names().begin())];
    d.zeta = r.number("zeta", -1, Bounds::closed(1e-4, 0.5));
    if (!read_drive_axes(r, d)) return std::nullopt;
    return d;
}

bool same_panel(const ResonanceDrive& a, const ResonanceDrive& b) {
    if (a.load.drive != b.load.drive) return false;
    const auto& x = a.load.axes;
    const auto& y = b.load.axes;
    return (x[0] == y[0] && x[1] == y[1]) || (x[0] == y[1] && x[1] == y[0]);
}

void check_distinct(MapReader& top, const std::vector<ResonanceDrive>& drives) {
    for (std::size_t i = 0; i < drives.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (same_panel(drives[i], drives[j])) {
                top.diagnostics().error(
                    drives[i].position,
                    fmt::format("expected each drive and its axes once (a panel each), got "
                                "drive {} repeating drive {}",
                                i + 1, j + 1));
                break;
            }
}

std::optional<SpacecraftColumn> read_body(MapReader& top) {
    const auto f = top.required("body", "a mapping {C1, T} or {moments, omega}");
    if (!f) return std::nullopt;
    if (!f->node->is_mapping()) {
        top.diagnostics().error(f->at, fmt::format("expected 'body' to be a mapping {{C1, T}} "
                                                   "or {{moments, omega}}, got {}",
                                                   describe(*f->node)));
        return std::nullopt;
    }
    MapReader r(*f->node, top.diagnostics(), "the body");
    for (const char* key : {"C1", "T", "moments", "omega"}) r.allow(key);
    if (!r.reject_unknown("a torque-free body")) return std::nullopt;
    SpacecraftColumn c;
    c.position = f->at;
    if (!read_torque_free_body(r, c, f->at, "the body")) return std::nullopt;
    return c;
}

// rk4: 0 to 16 values of ω_s / Ω0 inside the range.
void read_rk4(MapReader& top, ResonanceSpec& spec) {
    const auto f = top.field("rk4");
    if (!f) return;
    bool ok = f->node->is_sequence() && f->node->items.size() <= 16;
    std::vector<double> v;
    for (std::size_t i = 0; ok && i < f->node->items.size(); ++i) {
        const auto x = number_value(f->node->items[i]);
        ok = x && *x >= spec.range.lo && *x <= spec.range.hi;
        if (ok) v.push_back(*x);
    }
    if (ok) {
        spec.rk4 = v;
        return;
    }
    top.diagnostics().error(f->at, fmt::format("expected 'rk4' to be a list of 0 to 16 values of "
                                               "ω_s/Ω0 within 'range' [{}, {}], got {}",
                                               spec.range.lo, spec.range.hi, describe(*f->node)));
}

// A load that is zero at all times (the acceleration of a symmetric top's constant axis)
// leaves the mode at rest: nothing to draw.
void check_loads(MapReader& top, const ResonanceSpec& spec) {
    if (!(spec.body.T > 0)) return;
    const core::BodySpectrum body =
        core::body_series(spec.body.inertia, spec.body.omega0, spec.series_tolerance);
    for (std::size_t i = 0; i < spec.drives.size(); ++i) {
        const core::FourierCoefficients g =
            core::drive_series(body, spec.drives[i].load, spec.series_tolerance);
        if (g.largest() > 0) continue;
        top.diagnostics().error(spec.drives[i].position,
                                fmt::format("expected drive {} to load the mode, got a load that "
                                            "is zero at all times (a constant rate)",
                                            i + 1));
    }
}

}  // namespace

}  // namespace detail

const KeyTable<ResonanceSpec>& ResonanceSpec::keys() {
    using S = ResonanceSpec;
    static const KeyTable<S> table{
        {"body",
         {},
         Bounds::any(),
         "`{C1, T}` or `{moments, omega}`, as a spacecraft column",
         "mapping",
         "(required)"},
        {"drives", {}, Bounds::any(), "1 to 12 drives, below", "list of drives", "(required)"},
        {"zeta", &S::zeta, Bounds::closed(1e-4, 0.5),
         "the damping ratio ζ of every drive that gives none"},
        {"range", &S::range, Bounds::above_up_to(0, 1000), "the sweep of ω_s / Ω0"},
        {"samples", &S::samples, Bounds::closed(2, 20001),
         "sweep points over `range`, besides 13 about each n Ω0"},
        {"rk4",
         {},
         Bounds::any(),
         "0 to 16 values of ω_s / Ω0 within `range`: RK4 dots of every drive, besides the "
         "strongest allowed peak (the inset)",
         "list of numbers",
         "`[]`"},
        {"series_tolerance", &S::series_tolerance, Bounds::closed(1e-16, 1e-3),
         "the series of the body and of the products keep their terms above this of the "
         "largest"},
    };
    return table;
}

void read_spec(MapReader& top, ResonanceSpec& spec) {
    if (auto b = detail::read_body(top)) spec.body = *b;
    spec.drives = detail::read_items<ResonanceDrive>(
        top, "drives", "drive", 1, 12, "{drive: rate, axes: [1]}", true, detail::read_drive);
    read_keys(top, ResonanceSpec::keys(), spec);
    for (ResonanceDrive& d : spec.drives)
        if (d.zeta < 0) d.zeta = spec.zeta;
    detail::check_distinct(top, spec.drives);
    detail::read_rk4(top, spec);
    if (top.diagnostics().empty()) detail::check_loads(top, spec);
}

// Per drive, the RK4 references of reference_frequencies: each plan's steps (one RK4
// step of the body and the mode counts one).
Work work(const ResonanceSpec& spec, const FigureSettings& figure) {
    Work w;
    if (spec.drives.empty() || !(spec.body.T > 0)) return w;
    const core::BodySpectrum body =
        core::body_series(spec.body.inertia, spec.body.omega0, spec.series_tolerance);
    double strongest = 0, listed = 0;
    for (const ResonanceDrive& d : spec.drives) {
        const core::FourierCoefficients g = core::drive_series(body, d.load, spec.series_tolerance);
        const ReferenceFrequencies f = reference_frequencies(spec, d, g);
        auto steps = [&](double ws) {
            const core::Mode mode{ws, d.zeta};
            return core::reference_plan(spec.body.inertia, spec.body.omega0, body.epoch,
                                        core::steady_state(g, mode), mode, figure.tolerance)
                .steps();
        };
        if (f.strongest > 0) strongest += steps(f.strongest);
        for (double ws : f.listed) listed += steps(ws);
    }
    w.rk4_steps.value = strongest + listed;
    w.rk4_steps.keys = listed > strongest ? std::vector<std::string_view>{"rk4", "zeta", "drives"}
                                          : std::vector<std::string_view>{"zeta", "drives", "rk4"};
    w.rk4_steps.keys.push_back("body");
    return w;
}

}  // namespace quartic::report
