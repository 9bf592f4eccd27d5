// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// One column of the spacecraft figure (Fig. 2, sec:spacecraft), solved: the torque-free
// body, the time origin its panels start from, its analytic and RK4 spectra over one
// period from that origin and their agreement, and the values drawn, per principal axis
// (major, intermediate, minor) in the units of the column (the scaled rates y of
// eq:asym_euler for the normalized form, ω otherwise). Part of the spacecraft kind's
// result (spec.hpp), so it names the spec and the column without including them.
#include <array>
#include <vector>

#include "core/body_spectrum.hpp"
#include "core/rigid_body.hpp"

namespace quartic::report {
struct SpacecraftColumn;
struct SpacecraftSpec;
class Json;
}  // namespace quartic::report

namespace quartic::report::detail {

struct SpacecraftSolution {
    explicit SpacecraftSolution(const SpacecraftColumn& c);

    const SpacecraftColumn* column;
    core::TorqueFreeBody body;
    // The time the panels and spectra start from. The normalized form starts at the
    // paper's canonical phase y = (√C1, 0, √C3) (eq:proof_space_class), wherever on the
    // orbit y(0) lies; a body given by moments and ω starts at t = 0 (its spectrum at the
    // core's epoch, spectral_epoch).
    double origin = 0;
    double spectrum_origin = 0;
    // The user axis (0..2) of principal axes 1, 2, 3; and y = unit[u] ω_u per user axis.
    std::array<int, 3> user_axis{};
    core::Vec3 unit{1, 1, 1};
    core::BodySpectrum analytic;                         // at spectrum_origin, in units of ω
    core::NumericalSpectrum numerical;                   // the same from RK4
    std::array<core::SpectrumAgreement, 3> agreement{};  // per user axis
    double max_error() const;                            // the worst axis
    double max_relative() const;                         // the worst axis
    double dt = 0;                                       // RK4 step, T / rk4_steps
};

// Solves a column: n_max harmonics for the agreement (all the Fourier projection
// resolves), `significant` the relative size of the harmonics checked relatively.
SpacecraftSolution solve_column(const SpacecraftColumn& c, const SpacecraftSpec& spec,
                                double significant);

// The time row of one column: times since the origin over `periods` periods, RK4 at
// every line point and the series at every dot, per principal axis, in the column's
// units; and the largest |series − RK4| over all of them relative to the largest |value|.
struct TimeSamples {
    std::vector<double> line_t, dot_t;
    std::array<std::vector<double>, 3> rk4, series;  // rk4 at line_t, series at dot_t
    double max_error = 0;
    double energy_drift = 0;
};
TimeSamples time_samples(const SpacecraftSolution& s, const SpacecraftSpec& spec);

// The weight of harmonic n of principal axis p (1..3) in the column's units: |c_n|,
// |s_n|, and for n = 0 the paper's c0 = 2·DC (eq:spectral_osc writes the DC term c0/2),
// from a spectrum.
double drawn_weight(const SpacecraftSolution& s, const core::BodySpectrum& spectrum, int p, int n);

// The continuum kernel through the lines of principal axis p (body_spectrum.hpp's
// line_envelope) in the column's units.
double drawn_envelope(const SpacecraftSolution& s, int p, double frequency);

// The JSON record of a column: its body (C1, C3, k, T, Ω0, branch), per axis the class,
// regime, parity, DC, analytic harmonics and the analytic and RK4 coefficients up to
// n_shown, and the agreement.
Json column_json(const SpacecraftSolution& s, const TimeSamples& t, int n_shown,
                 const SpacecraftSpec& spec, double tolerance);

}  // namespace quartic::report::detail
