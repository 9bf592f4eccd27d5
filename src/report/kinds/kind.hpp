// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What every figure kind provides (its entry in the registry, registry.hpp). A kind is one
// folder, src/report/kinds/KIND/ (docs/design.md §1, "Adding a figure kind"):
//
//   spec.hpp   the spec, its result and the kind's functions:
//     struct WickSpec {
//         static constexpr std::string_view name = "wick";
//         static constexpr FigureSize default_size{10, 5};
//         static const KeyTable<WickSpec>& keys();
//         ...members with their defaults...
//     };
//     struct WickResult { ...the numbers, the curves... };
//   read.cpp   the key table, the reader and the cost estimate:
//     void read_spec(MapReader&, WickSpec&);   // keys and physics checks
//     Work work(const WickSpec&, const FigureSettings&);  // work.hpp; the common keys
//                                                         // too (resonance: `tolerance`)
//   figure.cpp compute, then draw:
//     WickResult compute(const Experiment&, const WickSpec&);     // no plot:: here
//     Json figure_data(const Experiment&, const WickSpec&, const WickResult&);  // NAME.json
//     std::vector<Metric> figure_metrics(const Experiment&, const WickSpec&,
//                                        const WickResult&);  // optional
//     plot::Figure draw(const Experiment&, const WickSpec&, const WickResult&,
//                       const plot::Style&);
//
// plus templates/starter-wick.yaml and a section of templates/SCHEMA.md. FigureKind below,
// the exhaustive dispatch of registry.cpp and ComputedKind in figures/builders.cpp make a
// kind that lacks one of them a compile error.
//
// Optional capabilities are declared the same way, as functions of the spec, and found at
// compile time with a concept (`if constexpr (Animates<Spec>)`); a kind without one says
// nothing. The first is an animation (kinds/animation.hpp; docs/design.md §1, "Optional
// capabilities"; the attitude kind has it, kinds/attitude/animation.cpp):
//
//     std::optional<AnimationPlan> animation(const WickSpec&);  // nullopt: none asked for
//     void set_animation(WickSpec&, const std::vector<AnimationFormat>&);  // --format
//     plot::Figure animation_frame(const Experiment&, const WickSpec&, const WickResult&,
//                                  const plot::Style&, int k);
//
// The registry answers animation_info and the file names from the plan, figures/builders.cpp
// keeps the result beside the figure (BuiltFigure::animation), and the pipeline encodes
// frame k = 0 .. frames - 1 into each format of the plan, so neither the pipeline nor the
// HTML page names a kind.
//
// A kind whose data lists what the drawn layout decides (the labels a 3D view has room
// for: polhodes, spectral_landscape) completes its result in the style, before the data
// and the drawing are made from it, so that both read one source:
//
//     void lay_out(const Experiment&, const WickSpec&, WickResult&, const plot::Style&);
#include <array>
#include <concepts>
#include <string_view>
#include <utility>

#include "report/kinds/key_table.hpp"
#include "report/kinds/work.hpp"
#include "report/metric.hpp"

namespace quartic::plot {
struct Style;
struct Figure;
}  // namespace quartic::plot

namespace quartic::report {

struct Experiment;
struct FigureSettings;
class Json;

// [width_in, height_in]: the size of the kind's reference figure.
using FigureSize = std::array<double, 2>;

template <class Spec>
concept FigureKind = std::default_initializable<Spec> && requires(MapReader& top, Spec& spec) {
    { Spec::name } -> std::convertible_to<std::string_view>;
    { Spec::default_size } -> std::convertible_to<FigureSize>;
    { Spec::keys() } -> std::same_as<const KeyTable<Spec>&>;
    read_spec(top, spec);
} && requires(const Spec& spec, const FigureSettings& figure) {
    { work(spec, figure) } -> std::same_as<Work>;
};

}  // namespace quartic::report
