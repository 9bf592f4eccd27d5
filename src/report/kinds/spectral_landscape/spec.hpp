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
#include "core/spectral.hpp"
#include "render3d/camera.hpp"
#include "report/figures/view_label.hpp"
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
    double elevation = 40;  // degrees above the frequency-distance plane
};

void read_spec(MapReader& top, SpectralLandscapeSpec& spec);
Work work(const SpectralLandscapeSpec& spec, const FigureSettings& figure);

// A line of a ridge: the harmonic n at n Ω0 (n = 0: the DC term, drawn as c0 = 2 dc), its
// weight |c_n| or |s_n| and the continuum kernel at its frequency, both divided by the
// ridge's scale.
struct LandscapeLine {
    int n = 0;
    double frequency = 0, weight = 0, envelope = 0;
};

// One energy of the family at a distance from the separatrix: the quartic's spectral
// parameters and the scaling of its coefficients (1 for an archetype). A body is in the
// normalized form C1 = 1, C3 = 1 − δ (trapped: L circles axis 1) or C3 = 1, C1 = 1 − δ
// (crossing: L circles axis 3), started at y(0) = (√C1, 0, √C3).
struct LandscapeRidge {
    double distance = 0;
    double energy = 0;  // ε (archetype); 2 I2 E/L² − 1 (body)
    double C1 = 0, C3 = 0;
    core::SpectralParams p;
    double scale = 1;
    std::vector<LandscapeLine> lines;  // every line up to frequency_max, below the floor too
};

// One side: its ridges and the kernel surface through their tops, the kernel at
// surface_distances (4 per ridge spacing, log grid) × surface_frequencies (0 to
// frequency_max).
struct LandscapePanel {
    LandscapeSide side = LandscapeSide::trapped;
    std::vector<LandscapeRidge> ridges;
    std::vector<double> surface_distances, surface_frequencies;
    std::vector<std::vector<double>> surface;  // [distance][frequency]
};

struct SpectralLandscapeResult {
    double separatrix_energy = 0;  // of the archetype; 0 with an axis
    // log10 of the weight axis: from weight_floor to the largest weight rounded up
    double weight_log_lo = 0, weight_log_hi = 1;
    std::vector<LandscapePanel> panels;  // one a side
    // lay_out, in the style: the 3D axes' lines and tick marks, the camera fitted to them
    // and their labels, and each panel's labels that the drawn layout has room for.
    std::vector<std::vector<render3d::Vec3>> axis_segments;
    render3d::Camera camera;
    std::vector<std::vector<detail::ViewLabel>> labels;
};

SpectralLandscapeResult compute(const Experiment& e, const SpectralLandscapeSpec& spec);
void lay_out(const Experiment& e, const SpectralLandscapeSpec& spec, SpectralLandscapeResult& r,
             const plot::Style& style);
Json figure_data(const Experiment& e, const SpectralLandscapeSpec& spec,
                 const SpectralLandscapeResult& r);
plot::Figure draw(const Experiment& e, const SpectralLandscapeSpec& spec,
                  const SpectralLandscapeResult& r, const plot::Style& style);

}  // namespace quartic::report
