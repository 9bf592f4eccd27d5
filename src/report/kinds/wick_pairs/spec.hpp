// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// kind: wick_pairs: the Wick rotation t → iτ of every bound regime (Discussion;
// docs/design.md §2, "Wick rotation to imaginary time"): one row per chosen regime and
// energy (real-time motion, its imaginary-time image up to the blow-up at τ* = κ/Ω_L, the
// real-time spectrum against e^{-nΩ0 τ*}) and a summary panel, Ω_L τ* from the RK4
// escape against κ read off the real-time spectrum for a sweep of energies.
#include <string>
#include <string_view>
#include <vector>

#include "core/taxonomy.hpp"
#include "core/wick.hpp"
#include "report/diagnostics.hpp"
#include "report/kinds/kind.hpp"

namespace quartic::report {

// The bound regimes of the taxonomy (docs/design.md §2, "Regimes"), as rows name them.
struct WickRegime {
    std::string_view name;
    core::Archetype archetype;
    std::string_view energies;  // the bound periodic energies, as messages say them
    double lo = 0, hi = 0;      // those energies: lo < ε < hi
    std::string_view words;     // the paper's name of the regime, as figures print it
};
// single_well (+1,+1), pure_quartic (+1,0), double_well_over (+1,-1) ε > 0,
// double_well_inside (+1,-1) -1/2 < ε < 0, barrier_well (-1,+1), harmonic (0,+1).
const std::vector<WickRegime>& wick_regimes();
const WickRegime& wick_regime(std::string_view name);  // one of wick_regimes()

struct WickPairsRow {
    std::string label;   // empty unless given
    std::string regime;  // a name of wick_regimes()
    double epsilon = 0;  // the backbone energy ε, inside the regime's bound energies
    Position position;
    Position epsilon_at;
};

struct WickPairsSpec {
    static constexpr std::string_view name = "wick_pairs";
    static constexpr FigureSize default_size{13, 16};
    static const KeyTable<WickPairsSpec>& keys();

    std::vector<WickPairsRow> rows;  // 1..8
    int samples = 400;               // line points per panel
    int markers = 25;                // RK4 dots per image
    int sweep = 8;                   // energies per regime in the summary panel
    double escape_level = 1e8;       // |Q| at which the RK4 image has escaped
    double spectrum_floor = 1e-12;   // harmonics drawn down to this fraction of the largest
};

void read_spec(MapReader& top, WickPairsSpec& spec);
Work work(const WickPairsSpec& spec, const FigureSettings& figure);

// One image (a bounce or a transit) against its RK4 reference, and its drawn curve.
struct WickImageCheck {
    core::WickImage w;
    core::WickTrajectory rk4;
    double max_relative_error = 0;       // |RK4 - closed form| / max(|Q|, scale), |τ| <= 0.9 τ*
    double escape = 0;                   // the time the closed form reaches the escape level
    double reach = 0;                    // the half width of the image panel's time axis
    std::vector<double> dots_t, dots_q;  // the RK4 dots inside the box
    std::vector<double> t, q;            // the closed form, NaN where it leaves the box
};

// A real-time curve: its name (cos, sin of the harmonic archetype; sn, cn, dn) and q(t).
struct WickRealCurve {
    std::string name;
    std::vector<double> q;
};

struct WickPairsRowResult {
    std::vector<WickRealCurve> real;  // over t = 0 .. T
    std::vector<double> real_t;
    std::vector<WickImageCheck> images;  // the bounce or transit; both for (0,+1)
    double y_top = 0;                    // the top of the image panel
    core::DecayReading decay;            // τ* read off the real-time spectrum
    // The real-time spectrum: c0 = 2 DC at ω = 0 and |c_n| or |s_n| at nΩ0, down to
    // spectrum_floor; the line (4Ω0/ζ) e^{-ωτ*} over 0 .. w_max (empty for τ* = ∞).
    std::vector<double> frequency, weight;
    double w_max = 0;
    std::vector<double> envelope_f, envelope;
};

// A point of the summary sweep: κ of the real-time motion, κ read off its spectrum (rate ×
// Ω_L/Ω0) and Ω_L τ* from the RK4 escape.
struct WickSweepPoint {
    double epsilon = 0, kappa = 0, kappa_spectrum = 0, omega_tau_rk4 = 0;
    bool strict = true;
};
struct WickSweep {
    const WickRegime* regime = nullptr;  // every regime with a finite τ*
    std::vector<WickSweepPoint> points;
};

struct WickPairsResult {
    std::vector<WickPairsRowResult> rows;
    std::vector<WickSweep> sweep;
    double worst = 0;  // the sweep's largest |Ω_L τ* − κ_spectrum| / κ_spectrum
};

WickPairsResult compute(const Experiment& e, const WickPairsSpec& spec);
Json figure_data(const Experiment& e, const WickPairsSpec& spec, const WickPairsResult& r);
std::vector<Metric> figure_metrics(const Experiment& e, const WickPairsSpec& spec,
                                   const WickPairsResult& r);
plot::Figure draw(const Experiment& e, const WickPairsSpec& spec, const WickPairsResult& r,
                  const plot::Style& style);

}  // namespace quartic::report
