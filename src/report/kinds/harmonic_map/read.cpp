// SPDX-License-Identifier: BSD-3-Clause
// kind: harmonic_map: a family of bodies swept over one design parameter, the structural
// modes to avoid, read and checked against the geometry (templates/SCHEMA.md).
#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/error.hpp"
#include "report/kinds/harmonic_map/spec.hpp"

namespace quartic::report {

core::BodyFamily FamilySpec::family() const {
    switch (sweep) {
    case core::Sweep::energy_ratio: return core::BodyFamily::energy_sweep(moments, momentum);
    case core::Sweep::moving_mass:
        return core::BodyFamily::moving_mass(moments, axis, mass, hold, spin);
    case core::Sweep::rod_pair:
    case core::Sweep::tip_mass_pair:
        return core::BodyFamily::appendage(sweep, moments, axis, mass, hub_radius, hold, spin);
    }
    return core::BodyFamily::energy_sweep(moments, momentum);
}

namespace detail {

namespace {

const std::vector<std::string> sweep_names{"moving_mass", "rods", "tip_masses", "energy_ratio"};

core::Sweep sweep_of(const std::string& name) {
    if (name == "rods") return core::Sweep::rod_pair;
    if (name == "tip_masses") return core::Sweep::tip_mass_pair;
    if (name == "energy_ratio") return core::Sweep::energy_ratio;
    return core::Sweep::moving_mass;
}

// What parameter the range holds, for messages.
std::string range_meaning(core::Sweep s) {
    switch (s) {
    case core::Sweep::moving_mass: return "the distances of the mass";
    case core::Sweep::rod_pair:
    case core::Sweep::tip_mass_pair: return "the appendage lengths";
    case core::Sweep::energy_ratio: return "the energy ratios 2 E I2 / L²";
    }
    return "the parameter";
}

// The spin held while the moments change: exactly one of omega, momentum.
bool read_spin(MapReader& r, FamilySpec& f) {
    const bool w = r.has("omega"), h = r.has("momentum");
    if (w == h) {
        r.diagnostics().error(r.position(),
                              fmt::format("expected either 'omega' (held fixed) or 'momentum' "
                                          "(the body-frame I ω, held fixed) in the family, got {}",
                                          w ? "both" : "neither"));
        return false;
    }
    f.hold = w ? core::SpinHold::omega : core::SpinHold::momentum;
    const std::string key = w ? "omega" : "momentum";
    const auto v = w ? read_vec3(r, key, {"w1", "w2", "w3"}, Bounds::any())
                     : read_vec3(r, key, {"h1", "h2", "h3"}, Bounds::any());
    if (!v) return false;
    if ((*v)[0] == 0 && (*v)[1] == 0 && (*v)[2] == 0) {
        r.diagnostics().error(r.field(key)->at,
                              fmt::format("expected {} to be nonzero, got [0, 0, 0] "
                                          "(a body at rest)",
                                          r.subject(key)));
        return false;
    }
    f.spin = *v;
    return true;
}

// The range must stay inside the family's geometry (lengths >= 0, energy ratios strictly
// between I2/I1 and I2/I3).
bool check_range(MapReader& r, const FamilySpec& f) {
    const Position at = r.field("range")->at;
    const auto refuse = [&](const std::string& expected) {
        r.diagnostics().error(
            at, fmt::format("expected 'range' of the family ({}) to {}, got [{}, {}]",
                            range_meaning(f.sweep), expected, f.range.lo, f.range.hi));
        return false;
    };
    if (f.sweep == core::Sweep::rod_pair || f.sweep == core::Sweep::tip_mass_pair) {
        if (f.range.lo < 0) return refuse("be lengths at least 0");
    } else if (f.sweep == core::Sweep::energy_ratio) {
        std::array<double, 3> I{f.moments[0], f.moments[1], f.moments[2]};
        std::sort(I.begin(), I.end());
        const double lo = I[1] / I[2], hi = I[1] / I[0];
        if (!(f.range.lo > lo && f.range.hi < hi))
            return refuse(
                fmt::format("lie strictly between I2/I1 = {:.6g} and I2/I3 = {:.6g} "
                            "(rotation about the major and about the minor axis)",
                            lo, hi));
    }
    return true;
}

std::optional<FamilySpec> read_family(MapReader& top) {
    const auto f = top.required("family", "a mapping with 'sweep'");
    if (!f) return std::nullopt;
    if (!f->node->is_mapping()) {
        top.diagnostics().error(f->at, fmt::format("expected 'family' to be a mapping with "
                                                   "'sweep', got {}",
                                                   describe(*f->node)));
        return std::nullopt;
    }
    MapReader r(*f->node, top.diagnostics(), "the family");
    FamilySpec spec;
    spec.position = f->at;
    const auto name = read_choice(r, "sweep", sweep_names, true);
    if (!name) {
        for (const char* key :
             {"moments", "axis", "mass", "hub_radius", "omega", "momentum", "range"})
            r.allow(key);  // no sweep, no telling which keys belong: report only the sweep
        return std::nullopt;
    }
    spec.sweep = sweep_of(*name);
    const bool energy = spec.sweep == core::Sweep::energy_ratio;
    const bool appendage =
        spec.sweep == core::Sweep::rod_pair || spec.sweep == core::Sweep::tip_mass_pair;
    r.required("moments", "a list of 3 positive numbers [I1, I2, I3]");
    const auto I = read_moments(r, "moments", false);
    r.required("range", "[min, max]");
    const Interval range = read_interval(r, "range", {0, 0});
    bool ok = I.has_value() && range.lo < range.hi;
    if (energy) {
        spec.momentum = r.number("momentum", 1.0, Bounds::above(0));
    } else {
        r.allow("omega");
        r.allow("momentum");
        const auto axis = r.required("axis", "1, 2 or 3");
        spec.axis = static_cast<int>(r.integer("axis", 0, Bounds::closed(1, 3)));
        const auto mass = r.required_number("mass", Bounds::above(0));
        if (appendage) spec.hub_radius = r.number("hub_radius", 0.0, Bounds::closed(0, 1e12));
        ok = read_spin(r, spec) && axis && spec.axis != 0 && mass && ok;
        spec.mass = mass.value_or(0);
    }
    r.reject_unknown(fmt::format("a {} family", *name));
    if (!ok) return std::nullopt;
    spec.moments = *I;
    spec.range = range;
    if (!check_range(r, spec)) return std::nullopt;
    try {
        const core::BodyFamily fam = spec.family();
        for (double p : {range.lo, (range.lo + range.hi) / 2, range.hi}) fam.at(p);
    } catch (const core::DomainError& e) {
        top.diagnostics().error(f->at, fmt::format("expected the family to be bodies the core can "
                                                   "solve, got {}",
                                                   e.what()));
        return std::nullopt;
    }
    return spec;
}

// axes: a list of 1 to 3 distinct body axes 1, 2, 3.
std::optional<std::vector<int>> read_axes(MapReader& r) {
    const auto f = r.field("axes");
    if (!f) return std::vector<int>{};
    const std::size_t n = f->node->items.size();
    std::vector<int> axes;
    if (f->node->is_sequence() && n >= 1 && n <= 3) {
        for (const YamlNode& item : f->node->items) {
            const auto v = number_value(item);
            if (!v || !(*v == 1 || *v == 2 || *v == 3)) break;
            const int a = static_cast<int>(*v);
            if (std::find(axes.begin(), axes.end(), a) != axes.end()) break;
            axes.push_back(a);
        }
        if (axes.size() == n) return axes;
    }
    r.diagnostics().error(f->at, fmt::format("expected {} to be a list of 1 to 3 distinct body "
                                             "axes 1, 2, 3, got {}",
                                             f->subject, describe(*f->node)));
    return std::nullopt;
}

std::optional<core::StructuralMode> read_mode(const YamlNode& item, const std::string& owner,
                                              Diagnostics& diag) {
    MapReader r(item, diag, owner);
    for (const char* key : {"name", "frequency", "axes"}) r.allow(key);
    if (!r.reject_unknown("a structural mode")) return std::nullopt;
    core::StructuralMode m;
    m.name = r.text("name", owner);
    const auto f = r.required_number("frequency", Bounds::above_up_to(0, 1e6));
    const auto axes = read_axes(r);
    if (!f || !axes) return std::nullopt;
    m.frequency = *f;
    m.axes = *axes;
    return m;
}

}  // namespace

}  // namespace detail

const KeyTable<HarmonicMapSpec>& HarmonicMapSpec::keys() {
    using S = HarmonicMapSpec;
    static const KeyTable<S> table{
        {"family", {}, Bounds::any(), "below", "mapping", "(required)"},
        {"samples", &S::samples, Bounds::closed(2, 10001), "parameter grid points over `range`"},
        {"modes", {}, Bounds::any(), "0 to 32 modes, below", "list of modes", "none"},
        {"max_harmonic", &S::max_harmonic, Bounds::closed(1, 200), "the highest n"},
        {"threshold", &S::threshold, Bounds::closed(0, 1),
         "a crossing is reported when the line's weight is at least this times the largest "
         "coefficient (DC included) of the body there"},
        {"frequency_range",
         {},
         Bounds::any(),
         "0 ≤ min < max",
         "`[min, max]`",
         "from the lines drawn"},
    };
    return table;
}

void read_spec(MapReader& top, HarmonicMapSpec& spec) {
    if (auto f = detail::read_family(top)) spec.family = *f;
    spec.modes = detail::read_items<core::StructuralMode>(
        top, "modes", "mode", 0, 32, "{name: panel, frequency: 0.5}", false, detail::read_mode);
    read_keys(top, HarmonicMapSpec::keys(), spec);
    if (top.has("frequency_range"))
        spec.frequency_range = detail::read_interval(top, "frequency_range", {0, 1});
    if (spec.frequency_range && spec.frequency_range->lo < 0) {
        top.diagnostics().error(top.field("frequency_range")->at,
                                fmt::format("expected 'frequency_range' to be frequencies at least "
                                            "0, got [{}, {}]",
                                            spec.frequency_range->lo, spec.frequency_range->hi));
    }
}

// Spectral parameters at each grid point: no RK4, at most 10001 × 200 harmonics.
Work work(const HarmonicMapSpec&, const FigureSettings&) { return {}; }

}  // namespace quartic::report
