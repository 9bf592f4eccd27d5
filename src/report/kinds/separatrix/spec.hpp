// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// kind: separatrix: a separatrix motion, (+1,-1) at ε = 0 or (-1,+1) at ε = 1/2, from the
// continuum integral (eq:spectral_sep) against the closed form and RK4.
#include <optional>
#include <string>
#include <vector>

#include "core/spectral.hpp"
#include "core/taxonomy.hpp"
#include "report/diagnostics.hpp"
#include "report/kinds/kind.hpp"

namespace quartic::report {

struct SeparatrixCase {
    std::string label;
    core::Quartic quartic;
    bool backbone = false;
    core::Archetype archetype;  // (+1,-1) or (-1,+1)
    double default_dt = 0;      // the core's RK4 step from the closed form's start at t = 0
    Position position;
};

struct SeparatrixSpec {
    static constexpr std::string_view name = "separatrix";
    static constexpr FigureSize default_size{6, 4};
    static const KeyTable<SeparatrixSpec>& keys();

    std::vector<SeparatrixCase> cases;  // 1..8
    double t_end = 8;
    int samples = 400;
    int markers = 33;
    std::optional<double> dt;
};

void read_spec(MapReader& top, SeparatrixSpec& spec);
Work work(const SeparatrixSpec& spec, const FigureSettings& figure);

// One case: the continuum integral and RK4 against the closed form, on [0, t_end].
struct SeparatrixOutcome {
    std::string name;  // plain text, e.g. "(σ, γ) = (+1, −1), ε = 0"
    double energy = 0;
    core::SpectralParams params;
    double x0 = 0, v0 = 0;  // the closed form's state at t = 0
    double dt = 0;
    std::vector<double> q_integral, q_closed;  // at SeparatrixResult::t
    double integral_error = 0;                 // max |integral - closed form|
    std::vector<double> rk4_t, rk4_x;          // RK4 at the marker times it reached
    bool rk4_compensated = false;
    std::size_t rk4_samples = 0;
    double rk4_max_error = 0, rk4_departs_after = 0, rk4_runaway_after = 0;
    double energy_drift = 0;
};

struct SeparatrixResult {
    std::vector<double> t;  // the time grid of the curves
    std::vector<SeparatrixOutcome> cases;
};

SeparatrixResult compute(const Experiment& e, const SeparatrixSpec& spec);
Json figure_data(const Experiment& e, const SeparatrixSpec& spec, const SeparatrixResult& r);
std::vector<Metric> figure_metrics(const Experiment& e, const SeparatrixSpec& spec,
                                   const SeparatrixResult& r);
plot::Figure draw(const Experiment& e, const SeparatrixSpec& spec, const SeparatrixResult& r,
                  const plot::Style& style);

}  // namespace quartic::report
