#pragma once
// What every figure kind provides (its entry in the registry, registry.hpp):
//
//   struct WickSpec {                        // kinds/wick.hpp: the spec, defaults inline
//       static constexpr std::string_view name = "wick";
//       static constexpr FigureSize default_size{10, 5};
//       static const KeyTable<WickSpec>& keys();  // kinds/wick.cpp
//       ...members with their defaults...
//   };
//   void read_spec(MapReader&, WickSpec&);   // kinds/wick.cpp: keys and physics checks
//   Work work(const WickSpec&);              // kinds/wick.cpp: the cost estimate (work.hpp)
//   BuiltFigure build_figure(const Experiment&, const WickSpec&, const plot::Style&);
//                                            // figures/wick.cpp
//
// plus templates/starter-wick.yaml and a section of templates/SCHEMA.md. The concept
// below and the exhaustive dispatch of registry.cpp and figures/build.cpp make a kind
// that lacks one of them a compile error.
#include <array>
#include <concepts>
#include <string_view>
#include <utility>

#include "report/kinds/key_table.hpp"
#include "report/kinds/work.hpp"

namespace quartic::plot {
struct Style;
}

namespace quartic::report {

struct Experiment;
struct BuiltFigure;

// [width_in, height_in]: the size of the kind's reference figure.
using FigureSize = std::array<double, 2>;

template <class Spec>
concept FigureKind = std::default_initializable<Spec> && requires(MapReader& top, Spec& spec) {
    { Spec::name } -> std::convertible_to<std::string_view>;
    { Spec::default_size } -> std::convertible_to<FigureSize>;
    { Spec::keys() } -> std::same_as<const KeyTable<Spec>&>;
    read_spec(top, spec);
    { work(std::as_const(spec)) } -> std::same_as<Work>;
};

}  // namespace quartic::report
