// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// kind: resonance (sec:spacecraft, "Parity selection gives engineering leverage", A): the
// steady-state RMS response of a structural mode driven by a tumbling body, swept over
// the mode frequency ω_s, for loads read from the body's rates (core/resonance.hpp).
#include <array>
#include <string>
#include <vector>

#include "core/harmonic_map.hpp"
#include "core/resonance.hpp"
#include "report/diagnostics.hpp"
#include "report/kinds/kind.hpp"
#include "report/kinds/spacecraft/spec.hpp"

namespace quartic::report {

// One load on the mode, a panel of the figure.
struct ResonanceDrive {
    core::Load load;
    double zeta = 0.01;
    Position position;
};

struct ResonanceSpec {
    static constexpr std::string_view name = "resonance";
    static constexpr FigureSize default_size{12, 9};
    static const KeyTable<ResonanceSpec>& keys();

    SpacecraftColumn body;               // {C1, T} or {moments, omega}
    std::vector<ResonanceDrive> drives;  // 1..12
    double zeta = 0.01;                  // each drive's unless it gives its own
    Interval range{0.2, 8};              // ω_s / Ω0
    int samples = 801;                   // sweep points, besides those at each nΩ0
    std::vector<double> rk4;             // ω_s / Ω0 of the RK4 dots (and the inset's)
    double series_tolerance = 1e-16;     // truncation of the series and products
};

void read_spec(MapReader& top, ResonanceSpec& spec);
// The RK4 references run until their transients are below a tenth of the common
// `tolerance`, so their cost depends on it.
Work work(const ResonanceSpec& spec, const FigureSettings& figure);

struct ResonancePeak {
    int n = 0;
    double frequency = 0;  // n Ω0, the ω_s of the peak
    double rms = 0;
    bool allowed = false;  // the drive's series holds n Ω0
};

// The peaks at every n Ω0 within the range: the exact RMS there and whether the load's
// series holds the harmonic n.
std::vector<ResonancePeak> peaks_of(const ResonanceSpec& spec, const ResonanceDrive& d,
                                    const core::FourierCoefficients& g);

// Where a drive's RK4 references run: the strongest allowed peak (0 when the range holds
// none) and the spec's rk4 list, in units of ω_s.
struct ReferenceFrequencies {
    double strongest = 0;
    std::vector<double> listed;
};
ReferenceFrequencies reference_frequencies(const ResonanceSpec& spec, const ResonanceDrive& d,
                                           const core::FourierCoefficients& g);

struct ResonanceCheck {
    double omega_s = 0;
    double rms_exact = 0, rms_rk4 = 0;
    double energy_drift = 0;
};

struct DriveResult {
    core::FourierCoefficients series;  // the load g(τ), τ = t − epoch
    std::vector<double> omega_s, rms;  // the sweep
    std::vector<ResonancePeak> peaks;  // every n Ω0 in the range
    double forbidden_ratio = 0;        // NaN without a forbidden or an allowed peak
    std::vector<ResonanceCheck> rk4;   // by ω_s
    // The time-domain inset at the strongest allowed peak: the last period of the RK4
    // run against the exact steady state at the same times.
    double inset_omega_s = 0;
    std::vector<double> inset_t, inset_exact, inset_rk4;
};

struct ResonanceResult {
    double Omega0 = 0;
    std::array<core::Channel, 3> channels{};
    std::array<int, 3> principal{};  // 1 major .. 3 minor, per user axis
    std::vector<DriveResult> drives;
};

ResonanceResult compute(const Experiment& e, const ResonanceSpec& spec);
Json figure_data(const Experiment& e, const ResonanceSpec& spec, const ResonanceResult& r);
std::vector<Metric> figure_metrics(const Experiment& e, const ResonanceSpec& spec,
                                   const ResonanceResult& r);
plot::Figure draw(const Experiment& e, const ResonanceSpec& spec, const ResonanceResult& r,
                  const plot::Style& style);

}  // namespace quartic::report
