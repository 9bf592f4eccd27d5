// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// kind: validation: the spectral series against RK4, one panel per periodic motion.
#include <optional>
#include <string>
#include <vector>

#include "core/spectral.hpp"
#include "core/taxonomy.hpp"
#include "report/diagnostics.hpp"
#include "report/kinds/kind.hpp"

namespace quartic::report {

struct State {
    double x0 = 0;
    double v0 = 0;
};

// One periodic motion to compare, spectral series against RK4.
struct ValidationCase {
    std::string label;           // empty unless given
    core::Quartic quartic;       // given by (sigma, gamma): c4 = σ/2, c2 = γ
    bool backbone = false;       // given by (sigma, gamma); energy is then ε
    double energy = 0;           // E (ε for a backbone case)
    std::optional<State> start;  // absent: the paper's canonical initial condition
    core::Classification kind;   // a bound periodic regime: odd, even_dc or harmonic
    double T = 0;                // the period
    double default_dt = 0;       // the core's RK4 step from the start (core::default_rk4_step)
    Position position;           // of the case in the file
};

struct ValidationSpec {
    static constexpr std::string_view name = "validation";
    static constexpr FigureSize default_size{10, 6};
    static const KeyTable<ValidationSpec>& keys();

    std::vector<ValidationCase> cases;  // 1..48
    double periods = 1;
    int samples = 400;         // line points per panel
    int markers = 33;          // RK4 dots per panel
    std::optional<double> dt;  // RK4 step; absent: the core's default
    int columns = 3;
};

void read_spec(MapReader& top, ValidationSpec& spec);
Work work(const ValidationSpec& spec, const FigureSettings& figure);

// One case: its spectral series over `periods` periods against RK4.
struct ValidationOutcome {
    std::string name;  // plain text, e.g. "(+1, −1): ε = −0.25"
    State start;
    double time_shift = 0;
    int sign = 1;  // x(t) = sign · canonical(t + time_shift)
    core::SpectralParams params;
    std::vector<core::Harmonic> terms;  // the series' harmonics (none for a closed form)
    double dt = 0;
    std::vector<double> x, q;          // the series at x = t/T
    std::vector<double> rk4_x, rk4_q;  // the RK4 dots at their t/T
    double dc = 0;                     // the drawn DC term sign · Ω0/ζ (0: none)
    std::size_t rk4_samples = 0;
    double max_error = 0, energy_drift = 0;
};

struct ValidationResult {
    std::vector<ValidationOutcome> cases;
};

ValidationResult compute(const Experiment& e, const ValidationSpec& spec);
Json figure_data(const Experiment& e, const ValidationSpec& spec, const ValidationResult& r);
std::vector<Metric> figure_metrics(const Experiment& e, const ValidationSpec& spec,
                                   const ValidationResult& r);
plot::Figure draw(const Experiment& e, const ValidationSpec& spec, const ValidationResult& r,
                  const plot::Style& style);

}  // namespace quartic::report
