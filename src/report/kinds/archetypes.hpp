#pragma once
// kind: archetypes: the nine archetypes (σ, γ) and their potentials V(q)
// (eq:quartic_backbone, Fig. 1), bound regions shaded.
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
Work work(const ArchetypesSpec& spec);
BuiltFigure build_figure(const Experiment& e, const ArchetypesSpec& spec, const plot::Style& style);

}  // namespace quartic::report
