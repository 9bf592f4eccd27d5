#pragma once
// kind: separatrix: a separatrix motion, (+1,-1) at ε = 0 or (-1,+1) at ε = 1/2, from the
// continuum integral (eq:spectral_sep) against the closed form and RK4.
#include <optional>
#include <string>
#include <vector>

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
Work work(const SeparatrixSpec& spec);
BuiltFigure build_figure(const Experiment& e, const SeparatrixSpec& spec, const plot::Style& style);

}  // namespace quartic::report
