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
// Fig. 2: the rates of the principal axes over one period, and their parity-selected
// spectra with the continuum kernels and RK4's Fourier coefficients, one column per body.
BuiltFigure build_spacecraft(const Experiment& e, const SpacecraftSpec& spec, const plot::Style& style);
// The harmonic map (Campbell diagram) of a body family: allowed lines nΩ0 per axis and
// parity channel, structural modes, their crossings, the separatrix.
BuiltFigure build_harmonic_map(const Experiment& e, const HarmonicMapSpec& spec, const plot::Style& style);
// The flip interval T/2 and the plateau fraction against the distance to the separatrix.
BuiltFigure build_flip_timing(const Experiment& e, const FlipTimingSpec& spec, const plot::Style& style);

// Dispatches on e.spec.
BuiltFigure build_figure(const Experiment& e, const plot::Style& style);

}  // namespace quartic::report
