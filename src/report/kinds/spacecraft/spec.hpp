// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// kind: spacecraft (Fig. 2, sec:spacecraft): torque-free bodies, one column each, their
// rates over time and their parity-selected spectra.
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "core/rigid_body.hpp"
#include "report/diagnostics.hpp"
#include "report/kinds/kind.hpp"
#include "report/kinds/spacecraft/column.hpp"

namespace quartic::report {

enum class SpacecraftRow { time, spectrum };
std::string_view to_string(SpacecraftRow row);

// One torque-free body, a column of the figure. Either the paper's normalized form
// (C1 and the period T, C3 < C1 from the root finder: y(0) = (√C1, 0, √C3), drawn in the
// scaled rates y of eq:asym_euler) or moments and ω(0) (drawn in ω). Either way
// `inertia` and `omega0` are the body to solve and integrate.
struct SpacecraftColumn {
    std::string label;
    bool normalized = false;
    double C1 = 0;         // normalized: as given
    double C3 = 0;         // normalized: C1 k²
    double k = 0;          // normalized: sqrt(C3/C1)
    double T = 0;          // the body's period (eq:Dzhanibekov_period)
    core::Vec3 inertia{};  // as given (normalized: I1 > I2 > I3, default (8, 5, 3))
    core::Vec3 omega0{};
    core::Branch branch = core::Branch::c1_greater;
    Position position;  // of the column in the file
};

struct SpacecraftSpec {
    static constexpr std::string_view name = "spacecraft";
    static constexpr FigureSize default_size{10, 4};
    static const KeyTable<SpacecraftSpec>& keys();

    std::vector<SpacecraftColumn> columns;  // 1..6
    std::vector<SpacecraftRow> rows{SpacecraftRow::time, SpacecraftRow::spectrum};
    bool envelopes = true;             // the continuum kernels through the lines
    bool numerical_spectrum = true;    // RK4's Fourier coefficients over the lines
    Interval frequency_range{0, 4};    // the spectrum panels' frequency axis
    Interval weight_range{1e-3, 10};   // the spectrum panels' (logarithmic) weight axis
    double periods = 1;                // time panels: periods drawn
    int samples = 400;                 // time panels: points of the RK4 lines
    int markers = 33;                  // time panels: spectral dots
    int fourier_samples = 512;         // RK4 samples per period for the Fourier projection
    long rk4_steps = 32768;            // RK4 steps per period
    double relative_tolerance = 1e-6;  // relative agreement of the significant harmonics
};

namespace detail {
// A torque-free body, {C1, T, moments?} (the paper's normalized form) or {moments, omega},
// read from r (the caller allows its other keys) into c and checked to have a period;
// `at` is where its mapping stands and `owner` names it in messages.
bool read_torque_free_body(MapReader& r, SpacecraftColumn& c, Position at,
                           const std::string& owner);
}  // namespace detail

void read_spec(MapReader& top, SpacecraftSpec& spec);
Work work(const SpacecraftSpec& spec, const FigureSettings& figure);

// A column's spectrum panel, per principal axis p (index p - 1) in the column's units
// (column.hpp): the analytic lines the axis carries (eq:proof_space_class: its DC term as
// c0 = 2·DC at frequency 0, and its harmonics), the continuum kernel through them, and
// RK4's Fourier amplitudes at every harmonic of the frequency range.
struct SpacecraftSpectrum {
    std::vector<int> shown;  // the harmonics n >= 0 of the frequency range
    std::array<std::vector<double>, 3> line_frequency, line_weight;
    std::vector<double> envelope_frequency;  // empty without `envelopes`
    std::array<std::vector<double>, 3> envelope;
    std::vector<double> numerical_frequency;  // empty without `numerical_spectrum`
    std::array<std::vector<double>, 3> numerical_weight;
};

struct SpacecraftColumnResult {
    detail::SpacecraftSolution solution;
    detail::TimeSamples time;     // empty without a time row
    SpacecraftSpectrum spectrum;  // empty without a spectrum row
};

struct SpacecraftResult {
    int time_row = -1, spectrum_row = -1;  // the panel rows, -1 for a row not drawn
    std::vector<SpacecraftColumnResult> columns;
};

SpacecraftResult compute(const Experiment& e, const SpacecraftSpec& spec);
Json figure_data(const Experiment& e, const SpacecraftSpec& spec, const SpacecraftResult& r);
std::vector<Metric> figure_metrics(const Experiment& e, const SpacecraftSpec& spec,
                                   const SpacecraftResult& r);
plot::Figure draw(const Experiment& e, const SpacecraftSpec& spec, const SpacecraftResult& r,
                  const plot::Style& style);

}  // namespace quartic::report
