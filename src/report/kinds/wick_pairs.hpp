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
#include "report/diagnostics.hpp"
#include "report/kinds/kind.hpp"

namespace quartic::report {

// The bound regimes of the taxonomy (docs/design.md §2, "Regimes"), as rows name them.
struct WickRegime {
    std::string_view name;
    core::Archetype archetype;
    std::string_view energies;  // the bound periodic energies, as messages say them
    double lo = 0, hi = 0;      // those energies: lo < ε < hi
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
Work work(const WickPairsSpec& spec);
BuiltFigure build_figure(const Experiment& e, const WickPairsSpec& spec, const plot::Style& style);

}  // namespace quartic::report
