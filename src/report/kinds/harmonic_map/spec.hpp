// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// kind: harmonic_map (sec:spacecraft, parity selection): the allowed lines nΩ0 of a body
// family swept over one design parameter, against structural modes (a Campbell diagram).
#include <limits>
#include <optional>
#include <vector>

#include "core/body_family.hpp"
#include "core/harmonic_map.hpp"
#include "core/rigid_body.hpp"
#include "report/diagnostics.hpp"
#include "report/kinds/kind.hpp"

namespace quartic::report {

// A family of bodies swept over one parameter (core/body_family.hpp).
struct FamilySpec {
    core::Sweep sweep = core::Sweep::moving_mass;
    core::Vec3 moments{};   // the base body (energy_ratio: the body)
    int axis = 3;           // moving_mass, rods, tip_masses: the body axis 1..3
    double mass = 0;        // the point mass, or each rod / tip mass
    double hub_radius = 0;  // rods, tip_masses
    core::SpinHold hold = core::SpinHold::momentum;
    core::Vec3 spin{};    // ω (hold omega) or h = I ω (hold momentum)
    double momentum = 1;  // energy_ratio: |L|
    Interval range;       // distance, length, or energy ratio 2 E I2 / L²
    Position position;

    core::BodyFamily family() const;
};

struct HarmonicMapSpec {
    static constexpr std::string_view name = "harmonic_map";
    static constexpr FigureSize default_size{8, 5};
    static const KeyTable<HarmonicMapSpec>& keys();

    FamilySpec family;
    int samples = 201;                        // parameter grid points
    std::vector<core::StructuralMode> modes;  // 0..32
    int max_harmonic = 15;
    double threshold = 1e-3;                  // crossing weight relative to the member's largest
    std::optional<Interval> frequency_range;  // absent: from the lines drawn
};

void read_spec(MapReader& top, HarmonicMapSpec& spec);
Work work(const HarmonicMapSpec& spec, const FigureSettings& figure);

// A drawn point of one line (axis, n): nΩ0 at a member where the channel allows n and the
// weight reaches the threshold, NaN elsewhere; 0 at a separatrix parameter.
struct HarmonicLinePoint {
    double p = 0, f = std::numeric_limits<double>::quiet_NaN();
    int level = -1;  // weight shade 0, 1, 2 (>= 0.1, 0.01, less of the largest); -1: none
    core::Channel channel = core::Channel::odd_cosine;
};

struct HarmonicMapResult {
    core::HarmonicMap map;  // on the spec's grid: members, crossings, separatrix
    // Per axis 1..3 and n = 1..max_harmonic (index (axis - 1) max_harmonic + n - 1), on
    // the drawing grid: the map's members, its crossings, refined towards each separatrix.
    std::vector<std::vector<HarmonicLinePoint>> lines;
    Interval frequency;             // the frequency axis: the spec's, or up to the lines
    std::vector<double> residuals;  // |nΩ0 − mode| / mode at each crossing
    double worst_residual = 0;
};

HarmonicMapResult compute(const Experiment& e, const HarmonicMapSpec& spec);
Json figure_data(const Experiment& e, const HarmonicMapSpec& spec, const HarmonicMapResult& r);
std::vector<Metric> figure_metrics(const Experiment& e, const HarmonicMapSpec& spec,
                                   const HarmonicMapResult& r);
plot::Figure draw(const Experiment& e, const HarmonicMapSpec& spec, const HarmonicMapResult& r,
                  const plot::Style& style);

}  // namespace quartic::report
