// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// kind: archetypes: the nine archetypes (σ, γ) and their potentials V(q)
// (eq:quartic_backbone, Fig. 1), bound regions shaded.
#include <limits>
#include <optional>
#include <vector>

#include "core/taxonomy.hpp"
#include "report/kinds/kind.hpp"

namespace quartic::report {

struct ArchetypesSpec {
    static constexpr std::string_view name = "archetypes";
    static constexpr FigureSize default_size{10, 6};
    static const KeyTable<ArchetypesSpec>& keys();

    Interval q_range{-1.5, 1.5};
    Interval v_range{-1, 1};  // vertical range of V
    int samples = 400;
};

void read_spec(MapReader& top, ArchetypesSpec& spec);
Work work(const ArchetypesSpec& spec, const FigureSettings& figure);

// What Section 2 says about an archetype: the energies of its oscillatory motion
// (exclusive ends, the separatrix inside excluded), the q interval of the bound region,
// and its separatrix; and its potential over the spec's q grid.
struct ArchetypeFacts {
    core::Archetype archetype;
    bool bound = false;
    double lowest = 0, highest = 0;  // oscillation energies, lowest < ε < highest
    double q_bound = std::numeric_limits<double>::infinity();  // bound motion needs |q| < q_bound
    std::optional<double> separatrix;
    std::vector<double> saddles_q;  // where the separatrix leaves the barrier top
    std::vector<double> potential;  // V at ArchetypesResult::q
    // The shaded well of a bound archetype: min(V, top) at well_q, top the top of its
    // energies inside v_range.
    std::vector<double> well_q, well_v;
    double well_top = 0;
};

struct ArchetypesResult {
    std::vector<double> q;                   // the q grid of every curve
    std::vector<ArchetypeFacts> archetypes;  // rows σ = +1, −1, 0 of columns γ = +1, −1, 0
};

ArchetypesResult compute(const Experiment&, const ArchetypesSpec& spec);
Json figure_data(const Experiment&, const ArchetypesSpec& spec, const ArchetypesResult& r);
plot::Figure draw(const Experiment& e, const ArchetypesSpec& spec, const ArchetypesResult& r,
                  const plot::Style& style);

}  // namespace quartic::report
