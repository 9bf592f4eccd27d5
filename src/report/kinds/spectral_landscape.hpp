// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// kind: spectral_landscape (docs/design.md §2, "The spectral landscape"): the
// discrete-to-continuum transition at a separatrix (eq:spectral_sep, eq:proof_sep_limit)
// as a 3D waterfall. For energies approaching the separatrix of a quartic archetype, one
// ridge each: sticks at the frequencies nΩ0 with heights log10 |c_n| or |s_n|
// (eq:spectral_osc), the energy axis running in log distance to the separatrix, and over
// them the continuum kernel 2Ω0/(ζ cosh(κΩ/Ω_L)) (or sinh) as a translucent surface: the
// comb tightens (Ω0 → 0) while the envelope keeps its shape (κ → π/2). One panel per side
// of the separatrix.
#include <string_view>
#include <vector>

#include "core/rigid_body.hpp"
#include "report/kinds/kind.hpp"

namespace quartic::report {

// The side of the separatrix: trapped (inside a well, or between the barriers) or
// crossing (over the barrier of (+1, −1)).
enum class LandscapeSide { trapped, crossing };
std::string_view to_string(LandscapeSide s);  // "trapped", "crossing"

struct SpectralLandscapeSpec {
    static constexpr std::string_view name = "spectral_landscape";
    static constexpr FigureSize default_size{13, 5.5};
    static const KeyTable<SpectralLandscapeSpec>& keys();

    int sigma = 1, gamma = -1;  // an archetype with a separatrix: (+1, −1) or (−1, +1)
    int axis = 0;               // 1..3: a principal axis of the body with `moments` instead
    core::Vec3 moments{8, 5, 3};
    std::vector<LandscapeSide> sides;    // empty: every side the archetype has
    Interval distance_range{1e-8, 0.3};  // |ε − ε_sep|, log grid
    int ridges = 7;
    double frequency_max = 8;  // Ω in backbone units
    double weight_floor = 1e-6;
    double azimuth = -68;   // degrees about the weight axis from the frequency axis
    double elevation = 26;  // degrees above the frequency-distance plane
};

void read_spec(MapReader& top, SpectralLandscapeSpec& spec);
Work work(const SpectralLandscapeSpec& spec);
BuiltFigure build_figure(const Experiment& e, const SpectralLandscapeSpec& spec,
                         const plot::Style& style);

}  // namespace quartic::report
