// SPDX-License-Identifier: BSD-3-Clause
// kind: spectral_landscape, read and checked against the taxonomy (templates/SCHEMA.md).
#include "report/kinds/spectral_landscape/spec.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/taxonomy.hpp"

namespace quartic::report {

std::string_view to_string(LandscapeSide s) {
    return s == LandscapeSide::trapped ? "trapped" : "crossing";
}

namespace detail {
namespace {

std::string sign_name(int s) { return s > 0 ? "+1" : s < 0 ? "−1" : "0"; }

// sides: 1 or 2 distinct of trapped, crossing.
std::vector<LandscapeSide> read_sides(MapReader& top, std::vector<LandscapeSide> fallback) {
    return read_choice_list(top, "sides", {"trapped", "crossing"},
                            {LandscapeSide::trapped, LandscapeSide::crossing}, "side", 1, 2)
        .value_or(std::move(fallback));
}

}  // namespace
}  // namespace detail

const KeyTable<SpectralLandscapeSpec>& SpectralLandscapeSpec::keys() {
    using S = SpectralLandscapeSpec;
    static const KeyTable<S> table{
        {"sigma", &S::sigma, Bounds::closed(-1, 1),
         "σ of the backbone (eq:quartic_backbone); with γ an archetype that has a separatrix: "
         "(+1, −1) or (−1, +1)"},
        {"gamma", &S::gamma, Bounds::closed(-1, 1), "γ of the backbone"},
        {"axis", &S::axis, Bounds::closed(0, 3),
         "0: the archetype (σ, γ); 1, 2, 3: that principal axis of the torque-free body with "
         "`moments` instead, δ = 1 − C3/C1 (`trapped`: C1 > C3, L circling axis 1) or 1 − C1/C3 "
         "(`crossing`: C3 > C1), the weights in units of ω (sigma and gamma not given)"},
        {"moments",
         {},
         Bounds::any(),
         "positive, decreasing: the body's moments, with `axis` 1 to 3",
         "`[I1, I2, I3]`",
         "`[8, 5, 3]`"},
        {"sides",
         {},
         Bounds::any(),
         "`trapped` (inside a well of (+1, −1), between the barriers of (−1, +1)) and/or "
         "`crossing` (over the barrier of (+1, −1)): one panel each",
         "list of sides",
         "every side the archetype has"},
        {"distance_range", &S::distance_range, Bounds{1e-12, 0.5, false, true},
         "the distances \\|ε − ε_sep\\| of the ridges, on a logarithmic grid"},
        {"ridges", &S::ridges, Bounds::closed(2, 24), "energies, one ridge each"},
        {"frequency_max", &S::frequency_max, Bounds::above_up_to(0, 100),
         "the frequency axis runs from 0 to this (backbone units)"},
        {"weight_floor", &S::weight_floor, Bounds::above_up_to(1e-300, 1e-2),
         "the weight axis runs from this (log10) to the largest weight"},
        {"azimuth", &S::azimuth, Bounds::closed(-360, 360),
         "the camera's angle about the weight axis, in degrees from the frequency axis"},
        {"elevation", &S::elevation, Bounds::closed(5, 85),
         "the camera's angle above the frequency-distance plane, in degrees"},
    };
    return table;
}

void read_spec(MapReader& top, SpectralLandscapeSpec& spec) {
    read_keys(top, SpectralLandscapeSpec::keys(), spec);
    spec.sides = detail::read_sides(top, spec.sides);
    if (spec.axis > 0) {
        if (const auto I = detail::read_moments(top, "moments", true)) spec.moments = *I;
        for (const char* key : {"sigma", "gamma"})
            if (top.has(key))
                top.diagnostics().error(
                    top.key_position(key),
                    fmt::format("expected no '{}' with axis {} (the ridges are then the body's), "
                                "got it",
                                key, spec.axis));
        if (spec.sides.empty()) spec.sides = {LandscapeSide::trapped, LandscapeSide::crossing};
        return;
    }
    if (top.has("moments"))
        top.diagnostics().error(
            top.key_position("moments"),
            "expected 'moments' only with an axis 1, 2 or 3, got it with axis 0 "
            "(the archetype's ridges)");
    const bool separatrix =
        (spec.sigma == 1 && spec.gamma == -1) || (spec.sigma == -1 && spec.gamma == 1);
    const Position at = top.has("sigma") ? top.field("sigma")->at : top.position();
    if (!separatrix) {
        top.diagnostics().error(
            at, fmt::format("expected (sigma, gamma) to be an archetype with a separatrix, "
                            "(+1, −1) or (−1, +1), got ({}, {}), which has none",
                            detail::sign_name(spec.sigma), detail::sign_name(spec.gamma)));
        return;
    }
    if (spec.sides.empty()) {
        spec.sides = {LandscapeSide::trapped};
        if (spec.sigma == 1) spec.sides.push_back(LandscapeSide::crossing);
        return;
    }
    if (spec.sigma == -1 && std::find(spec.sides.begin(), spec.sides.end(),
                                      LandscapeSide::crossing) != spec.sides.end()) {
        const Position s = top.has("sides") ? top.field("sides")->at : top.position();
        top.diagnostics().error(s,
                                "expected 'sides' of (−1, +1) to be [trapped]: above its "
                                "barriers the motion is unbound, got crossing");
    }
}

// Spectral parameters and coefficients per ridge: no RK4.
Work work(const SpectralLandscapeSpec& spec, const FigureSettings&) {
    // figure.cpp: one view a side, in a row, 1.45 wide to 1 high.
    Work w;
    const int n = int(spec.sides.size());
    w.views = {n, 1, n, 1.45, {"sides"}};
    return w;
}

}  // namespace quartic::report
