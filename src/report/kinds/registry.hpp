// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The figure kinds: one entry each (kind.hpp says what an entry provides). Every list of
// kinds (the 'kind' key's choices, `quartic-report new`, the schema, the tests) is read
// from ExperimentSpec; a kind is added by adding its spec here.
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "report/kinds/archetypes/spec.hpp"
#include "report/kinds/attitude/spec.hpp"
#include "report/kinds/flip_timing/spec.hpp"
#include "report/kinds/harmonic_map/spec.hpp"
#include "report/kinds/inertia_modulation/spec.hpp"
#include "report/kinds/motifs/spec.hpp"
#include "report/kinds/polhodes/spec.hpp"
#include "report/kinds/resonance/spec.hpp"
#include "report/kinds/separatrix/spec.hpp"
#include "report/kinds/spacecraft/spec.hpp"
#include "report/kinds/spectral_landscape/spec.hpp"
#include "report/kinds/validation/spec.hpp"
#include "report/kinds/wick/spec.hpp"
#include "report/kinds/wick_pairs/spec.hpp"

namespace quartic::report {

struct Experiment;

using ExperimentSpec =
    std::variant<ArchetypesSpec, ValidationSpec, SeparatrixSpec, WickSpec, SpacecraftSpec,
                 HarmonicMapSpec, FlipTimingSpec, AttitudeSpec, WickPairsSpec, PolhodesSpec,
                 SpectralLandscapeSpec, ResonanceSpec, InertiaModulationSpec, MotifsSpec>;

// The names of the kinds, in the order of ExperimentSpec.
const std::vector<std::string>& kind_names();
// Those of the kinds that animate (kinds/animation.hpp), in the same order.
const std::vector<std::string>& animated_kind_names();

// The kind of a spec: kind_name(WickSpec{}) == "wick".
std::string_view kind_name(const ExperimentSpec& spec);

// The spec of a kind with every default, or nullopt for an unknown name.
std::optional<ExperimentSpec> default_spec(std::string_view name);

FigureSize default_size(const ExperimentSpec& spec);

// Reads the kind's keys into spec (its alternative chooses the reader).
void read_spec(MapReader& top, ExperimentSpec& spec);

// The kind's estimate of the work the spec asks for (work.hpp), given the common keys
// for the kinds whose cost depends on them. Not named `work`: a kind's spec converts to
// ExperimentSpec, so a kind without work(spec, figure) would call this one back.
Work estimate_work(const ExperimentSpec& spec, const FigureSettings& figure);

// The rows of the kind's key table in templates/SCHEMA.md.
std::vector<SchemaRow> kind_schema_rows(const ExperimentSpec& spec);

// The text of templates/starter-NAME.yaml, compiled in; nullopt for an unknown kind.
std::optional<std::string_view> starter_text(std::string_view name);

// The optional capabilities (kind.hpp), answered for every kind; a kind without one has
// none. The animation (kinds/animation.hpp): its plan, nullopt when none is asked for or
// the kind does not animate.
std::optional<AnimationPlan> animation_info(const Experiment& e);
int animation_frame_count(const Experiment& e);  // 0 when it has none

// The names of its files, NAME.gif and NAME.mp4 in the plan's order; none without one.
std::vector<std::string> animation_names(const Experiment& e);

// Replaces the animation formats of an experiment whose kind animates (--format); other
// kinds are left as they are. Throws std::invalid_argument, e unchanged, when no writer
// can take the plan: MP4 with an odd side (H.264 in yuv420p halves the chroma planes).
void set_animation(Experiment& e, const std::vector<AnimationFormat>& formats);

}  // namespace quartic::report
