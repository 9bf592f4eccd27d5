// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// kind: wick: the Wick rotation (0,+1) -> (0,-1) (Discussion, Fig. S1): real-time
// amplitude² ε; the imaginary-time bounce uses -ε, the transit +ε.
#include <string>
#include <vector>

#include "report/kinds/kind.hpp"

namespace quartic::report {

struct WickSpec {
    static constexpr std::string_view name = "wick";
    static constexpr FigureSize default_size{10, 5};
    static const KeyTable<WickSpec>& keys();

    Interval t_range{-4, 4};
    Interval y_range{-4, 4};
    double energy = 1;
    int samples = 400;
    int markers = 33;
};

void read_spec(MapReader& top, WickSpec& spec);
Work work(const WickSpec& spec, const FigureSettings& figure);

// One imaginary-time branch of (0,-1) against RK4 on U = -x².
struct ImaginaryTimeBranch {
    std::string name;       // "bounce", "transit": JSON and metric name
    double x0 = 0, v0 = 0;  // state at τ = 0
    double energy = 0;
    std::size_t rk4_samples = 0;
    double max_relative_error = 0;       // |RK4 - q| / max(|q|, √ε)
    double energy_drift = 0;             // of the RK4 reference
    std::vector<double> dots_t, dots_q;  // the RK4 dots inside the box
};

struct WickResult {
    double energy = 0, amplitude = 0, Omega0 = 0;  // ε, √ε, Ω0 of (0,+1)
    std::vector<double> t;                         // the time grid of the curves
    // √ε cos, sin of real time (0,+1); √ε cosh, sinh of imaginary time (0,-1); and the
    // separatrix √ε e^{Ω0 τ}/2 at ε = 0.
    std::vector<double> cos_q, sin_q, cosh_q, sinh_q, separatrix_q;
    std::vector<ImaginaryTimeBranch> branches;  // bounce, transit
};

WickResult compute(const Experiment&, const WickSpec& spec);
Json figure_data(const Experiment&, const WickSpec& spec, const WickResult& r);
std::vector<Metric> figure_metrics(const Experiment& e, const WickSpec& spec, const WickResult& r);
plot::Figure draw(const Experiment& e, const WickSpec& spec, const WickResult& r,
                  const plot::Style& style);

}  // namespace quartic::report
