#include "report/figures/builders.hpp"

#include <variant>

namespace quartic::report {
namespace {

template <class Spec>
concept HasBuilder = requires(const Experiment& e, const Spec& spec, const plot::Style& style) {
    { build_figure(e, spec, style) } -> std::same_as<BuiltFigure>;
};

template <std::size_t... I>
constexpr bool all_built(std::index_sequence<I...>) {
    return (HasBuilder<std::variant_alternative_t<I, ExperimentSpec>> && ...);
}
static_assert(all_built(std::make_index_sequence<std::variant_size_v<ExperimentSpec>>{}),
              "every kind of ExperimentSpec needs build_figure(const Experiment&, const "
              "KindSpec&, const plot::Style&) in figures/KIND.cpp");

}  // namespace

BuiltFigure build_figure(const Experiment& e, const plot::Style& style) {
    return std::visit([&](const auto& spec) { return build_figure(e, spec, style); }, e.spec);
}

}  // namespace quartic::report
