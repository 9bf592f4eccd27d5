// SPDX-License-Identifier: BSD-3-Clause
#include "report/figures/builders.hpp"

#include <type_traits>
#include <utility>
#include <variant>

namespace quartic::report {
namespace {

// A kind in its own folder: compute, then draw (kinds/kind.hpp).
template <class Spec>
concept ComputedKind = requires(const Experiment& e, const Spec& spec, const plot::Style& style) {
    compute(e, spec);
    { figure_data(e, spec, compute(e, spec)) } -> std::same_as<Json>;
    { draw(e, spec, compute(e, spec), style) } -> std::same_as<plot::Figure>;
};

template <class Spec>
concept HasMetrics = requires(const Experiment& e, const Spec& spec) {
    { figure_metrics(e, spec, compute(e, spec)) } -> std::same_as<std::vector<Metric>>;
};

// A kind whose data holds what the drawn layout decides, such as the labels a 3D view
// has room for: lay_out completes its result in the style before the data and the
// drawing are made from it (kinds/kind.hpp).
template <class Spec>
concept LaysOut = requires(const Experiment& e, const Spec& spec, const plot::Style& style) {
    lay_out(e, spec, std::declval<std::remove_cvref_t<decltype(compute(e, spec))>&>(), style);
};

// A kind of the older layout: one function computes and draws (figures/KIND.cpp).
template <class Spec>
concept HasBuilder = requires(const Experiment& e, const Spec& spec, const plot::Style& style) {
    { build_figure(e, spec, style) } -> std::same_as<BuiltFigure>;
};

template <std::size_t... I>
constexpr bool all_built(std::index_sequence<I...>) {
    using S = ExperimentSpec;
    return ((ComputedKind<std::variant_alternative_t<I, S>> ||
             HasBuilder<std::variant_alternative_t<I, S>>)&&...);
}
static_assert(all_built(std::make_index_sequence<std::variant_size_v<ExperimentSpec>>{}),
              "every kind of ExperimentSpec needs compute, figure_data and draw in "
              "kinds/KIND/figure.cpp (kinds/kind.hpp)");

template <class Spec>
BuiltFigure build(const Experiment& e, const Spec& spec, const plot::Style& style) {
    if constexpr (ComputedKind<Spec>) {
        auto result = compute(e, spec);
        if constexpr (LaysOut<Spec>) lay_out(e, spec, result, style);
        BuiltFigure out{draw(e, spec, result, style), figure_data(e, spec, result), {}};
        if constexpr (HasMetrics<Spec>) out.metrics = figure_metrics(e, spec, result);
        return out;
    } else {
        return build_figure(e, spec, style);
    }
}

}  // namespace

BuiltFigure build_figure(const Experiment& e, const plot::Style& style) {
    return std::visit([&](const auto& spec) { return build(e, spec, style); }, e.spec);
}

}  // namespace quartic::report
