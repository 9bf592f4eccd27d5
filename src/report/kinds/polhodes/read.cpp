// SPDX-License-Identifier: BSD-3-Clause
// kind: polhodes, read and checked against the physics of the torque-free body
// (templates/SCHEMA.md).
#include "report/kinds/polhodes/spec.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/polhode.hpp"
#include "core/spacecraft_setup.hpp"

namespace quartic::report {

std::string_view to_string(PolhodeProjection p) {
    switch (p) {
    case PolhodeProjection::none: return "none";
    case PolhodeProjection::p12: return "1-2";
    case PolhodeProjection::p13: return "1-3";
    case PolhodeProjection::p23: return "2-3";
    }
    return "none";
}

std::string_view to_string(PolhodeRole r) {
    return r == PolhodeRole::level ? "level" : r == PolhodeRole::separatrix ? "separatrix" : "body";
}

namespace detail {
namespace {

constexpr std::size_t max_deltas = 24;

// deltas: 1 to 24 numbers, each inside the range of the moments and not 0 (the
// separatrix is always drawn), no two equal.
std::vector<double> read_deltas(MapReader& top, const core::Vec3& spec_moments) {
    const core::PolhodeRange range = core::polhode_range(spec_moments);
    std::vector<double> out;
    const auto f = top.field("deltas");
    if (!f) return out;
    const std::string shape = fmt::format(
        "a list of 1 to {} distances δ = 2 I2 E/L² − 1, each in ({:.6g}, {:.6g}) (E between "
        "L²/(2 I1) and L²/(2 I3)) and not 0",
        max_deltas, range.lo, range.hi);
    if (!f->node->is_sequence() || f->node->items.empty() || f->node->items.size() > max_deltas) {
        top.diagnostics().error(f->at, fmt::format("expected {} to be {}, got {}", f->subject,
                                                   shape, describe(*f->node)));
        return out;
    }
    for (std::size_t i = 0; i < f->node->items.size(); ++i) {
        const YamlNode& item = f->node->items[i];
        const Field element{&item, item.position, fmt::format("δ {} of {}", i + 1, f->subject)};
        const auto d = read_number(element, Bounds::any(), top.diagnostics());
        if (!d) continue;
        if (!(*d > range.lo && *d < range.hi) || *d == 0) {
            top.diagnostics().error(
                item.position,
                fmt::format("expected {} to lie in ({:.6g}, {:.6g}) (an energy strictly between "
                            "L²/(2 I1) and L²/(2 I3)) and not 0 (the separatrix, always drawn), "
                            "got {}",
                            element.subject, range.lo, range.hi, *d));
            continue;
        }
        try {
            core::polhode_at(spec_moments, *d, 2);  // a δ within rounding of 0 is the separatrix
        } catch (const core::DomainError& e) {
            top.diagnostics().error(item.position,
                                    fmt::format("expected {} to be off the separatrix, got {}",
                                                element.subject, e.what()));
            continue;
        }
        for (double seen : out)
            if (seen == *d) {
                top.diagnostics().error(
                    item.position,
                    fmt::format("expected {} to be distinct, got {} twice", f->subject, *d));
            }
        out.push_back(*d);
    }
    return out;
}

std::optional<PolhodeView> read_view(const YamlNode& item, const std::string& owner,
                                     Diagnostics& diag) {
    MapReader r(item, diag, owner);
    PolhodeView v;
    v.azimuth = r.number("azimuth", v.azimuth, Bounds::closed(-360, 360));
    v.elevation = r.number("elevation", v.elevation, Bounds::closed(-85, 85));
    if (!r.reject_unknown("a view {azimuth, elevation}")) return std::nullopt;
    return v;
}

// A body: {T, C1} (the normalized form of Fig. 2) or {omega}; off the separatrix.
std::optional<PolhodeBody> read_body(const YamlNode& item, const std::string& owner,
                                     Diagnostics& diag, const core::Vec3& I) {
    MapReader r(item, diag, owner);
    for (const char* key : {"label", "T", "C1", "omega"}) r.allow(key);
    if (!r.reject_unknown("a polhode body {label, T, C1} or {label, omega}")) return std::nullopt;
    PolhodeBody b;
    b.label = r.text("label", "");
    b.position = item.position;
    if (r.has("omega") == r.has("T")) {
        diag.error(item.position,
                   fmt::format("expected exactly one of T (with optional C1: the normalized form "
                               "of Fig. 2) and omega in {}, got {}",
                               owner, r.has("omega") ? "both" : "neither"));
        return std::nullopt;
    }
    try {
        if (r.has("T")) {
            if (r.has("omega")) return std::nullopt;
            const auto T = r.required_number("T", Bounds::above(0));
            const double C1 = r.number("C1", 1, Bounds::above_up_to(0, 1e12));
            if (!T) return std::nullopt;
            const core::NormalizedBody n = core::normalized_body(C1, *T, I);
            b.C1 = C1;
            b.T = *T;
            b.omega0 = n.omega0;
        } else {
            if (r.has("C1")) {
                diag.error(
                    r.key_position("C1"),
                    fmt::format("expected 'C1' in {} only with T, got it with omega", owner));
                return std::nullopt;
            }
            const auto w = read_vec3(r, "omega", {"w1", "w2", "w3"}, Bounds::any());
            if (!w) return std::nullopt;
            b.omega0 = *w;
        }
        core::polhode(I, b.omega0, 2);
    } catch (const core::DomainError& e) {
        diag.error(item.position,
                   fmt::format("expected {} to be a body with a finite period off the separatrix "
                               "E = L²/(2 I2), got {}",
                               owner, e.what()));
        return std::nullopt;
    }
    return b;
}

}  // namespace
}  // namespace detail

const KeyTable<PolhodesSpec>& PolhodesSpec::keys() {
    using S = PolhodesSpec;
    static const KeyTable<S> table{
        {"moments", &S::moments, Bounds::any(), "the principal moments, I1 > I2 > I3"},
        {"count", &S::count, Bounds::closed(1, 24),
         "energy levels E_j = E1 + (E3 − E1) j/(count + 1), E1 = L²/(2 I1), E3 = L²/(2 I3) "
         "(a level within 1e-9 of the separatrix is left out); used without `deltas`"},
        {"deltas",
         {},
         Bounds::any(),
         "1 to 24 distances δ = 2 I2 E/L² − 1 to the separatrix, each in (I2/I1 − 1, I2/I3 − 1) "
         "and not 0; replaces `count`",
         "list of numbers",
         "none"},
        {"bodies",
         {},
         Bounds::any(),
         "0 to 3 bodies drawn thicker with arrows along their direction of travel: "
         "`{T, C1, label}` (the normalized form of the `spacecraft` columns, C1 default 1) or "
         "`{omega: [w1, w2, w3], label}`",
         "list of bodies",
         "`[]`"},
        {"views",
         {},
         Bounds::any(),
         "1 to 3 camera views `{azimuth, elevation}`: degrees about axis 3 from axis 1 "
         "(-360 to 360) and above the 1-2 plane (-85 to 85)",
         "list of views",
         "`[{azimuth: 35, elevation: 25}]`"},
        {"projection",
         {},
         Bounds::any(),
         "`none`, or a 2D panel beside the views with the polhodes projected on the principal "
         "plane `1-2`, `1-3` or `2-3`",
         "text",
         "`none`"},
        {"samples", &S::samples, Bounds::closed(16, 20000), "points per curve"},
    };
    return table;
}

void read_spec(MapReader& top, PolhodesSpec& spec) {
    read_keys(top, PolhodesSpec::keys(), spec);
    if (const auto p = detail::read_choice(top, "projection", {"none", "1-2", "1-3", "2-3"}, false))
        spec.projection = *p == "1-2"   ? PolhodeProjection::p12
                          : *p == "1-3" ? PolhodeProjection::p13
                          : *p == "2-3" ? PolhodeProjection::p23
                                        : PolhodeProjection::none;
    if (const auto f = top.field("views"); f) {
        auto views = detail::read_items<PolhodeView>(
            top, "views", "view", 1, 3, "{azimuth: 35, elevation: 25}", false, detail::read_view);
        if (!views.empty()) spec.views = std::move(views);
    }
    const core::Vec3 I = spec.moments;
    if (!(I[0] > I[1] && I[1] > I[2])) return;  // reported by read_keys
    spec.deltas = detail::read_deltas(top, I);
    // read_items would say "bodys": the count is checked here first.
    if (const auto f = top.field("bodies");
        f && f->node->is_sequence() && f->node->items.size() > 3) {
        top.diagnostics().error(f->at, fmt::format("expected 'bodies' to be a list of 0 to 3 "
                                                   "bodies, got a list of {} items",
                                                   f->node->items.size()));
        return;
    }
    spec.bodies = detail::read_items<PolhodeBody>(
        top, "bodies", "body", 0, 3, "{T: 16, label: \"T = 16\"}", false,
        [&](const YamlNode& item, const std::string& owner, Diagnostics& diag) {
            return detail::read_body(item, owner, diag, I);
        });
}

// The curves come from the spectral ω: no RK4, at most 24 + 2 + 3 curves of 20000 points.
Work work(const PolhodesSpec& spec, const FigureSettings&) {
    Work w;
    const int nv = int(spec.views.size());
    // figure.cpp: one row of the views, then the projection when asked for.
    w.views = {nv,
               1,
               nv + (spec.projection != PolhodeProjection::none ? 1 : 0),
               1,
               {"views", "projection"}};
    for (const PolhodeBody& b : spec.bodies) w.text_code_points.value += code_points(b.label);
    w.text_code_points.keys = {"bodies"};
    return w;
}

}  // namespace quartic::report
