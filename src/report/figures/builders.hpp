#pragma once
// One builder per experiment kind (templates/SCHEMA.md). Each takes the validated
// experiment and the style to draw with, and returns the figure, its data and metrics.
#include "plot/style.hpp"
#include "report/experiment.hpp"
#include "report/figures/built_figure.hpp"

namespace quartic::report {

// Fig. 1: the nine archetypes, bound ones shaded, oscillation energies dashed.
BuiltFigure build_archetypes(const Experiment& e, const ArchetypesSpec& spec, const plot::Style& style);
// Spectral lines against RK4 dots, one period per case, area to zero shaded.
BuiltFigure build_validation(const Experiment& e, const ValidationSpec& spec, const plot::Style& style);
// The continuum integral against the closed form and RK4 (eq:spectral_sep).
BuiltFigure build_separatrix(const Experiment& e, const SeparatrixSpec& spec, const plot::Style& style);
// Fig. S1: the Wick rotation (0,+1) -> (0,-1).
BuiltFigure build_wick(const Experiment& e, const WickSpec& spec, const plot::Style& style);

// Dispatches on e.spec.
BuiltFigure build_figure(const Experiment& e, const plot::Style& style);

}  // namespace quartic::report
