// SPDX-License-Identifier: BSD-3-Clause
#include "report/figures/builders.hpp"

#include <memory>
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

// A kind that animates (kinds/animation.hpp) draws its frames from the same result.
template <class Spec>
concept DrawsFrames = requires(const Experiment& e, const Spec& spec, const plot::Style& style) {
    { animation_frame(e, spec, compute(e, spec), style, 0) } -> std::same_as<plot::Figure>;
};

template <std::size_t... I>
constexpr bool all_animations_drawn(std::index_sequence<I...>) {
    using S = ExperimentSpec;
    return ((!Animates<std::variant_alternative_t<I, S>> ||
             DrawsFrames<std::variant_alternative_t<I, S>>)&&...);
}
static_assert(all_animations_drawn(std::make_index_sequence<std::variant_size_v<ExperimentSpec>>{}),
              "a kind with animation() and set_animation() needs animation_frame "
              "(kinds/animation.hpp)");

// The frames of e's animation, none when it asks for none: the result, the experiment and
// the style kept together, shared by the copies of the figure.
template <class Spec, class Result>
std::function<plot::Figure(int)> frames_of(const Experiment& e, const Spec& spec, Result result,
                                           const plot::Style& style) {
    if (!animation(spec)) return {};
    struct Clip {
        Experiment e;
        Result result;
        plot::Style style;
    };
    const auto clip = std::make_shared<const Clip>(Clip{e, std::move(result), style});
    return [clip](int k) {
        return animation_frame(clip->e, std::get<Spec>(clip->e.spec), clip->result, clip->style, k);
    };
}

template <std::size_t... I>
constexpr bool all_built(std::index_sequence<I...>) {
    using S = ExperimentSpec;
    return (ComputedKind<std::variant_alternative_t<I, S>> && ...);
}
static_assert(all_built(std::make_index_sequence<std::variant_size_v<ExperimentSpec>>{}),
              "every kind of ExperimentSpec needs compute, figure_data and draw in "
              "kinds/KIND/figure.cpp (kinds/kind.hpp)");

template <class Spec>
BuiltFigure build(const Experiment& e, const Spec& spec, const plot::Style& style) {
    auto result = compute(e, spec);
    if constexpr (LaysOut<Spec>) lay_out(e, spec, result, style);
    BuiltFigure out{draw(e, spec, result, style), figure_data(e, spec, result), {}, {}};
    if constexpr (HasMetrics<Spec>) out.metrics = figure_metrics(e, spec, result);
    if constexpr (Animates<Spec>) out.animation = frames_of(e, spec, std::move(result), style);
    return out;
}

}  // namespace

BuiltFigure build_figure(const Experiment& e, const plot::Style& style) {
    return std::visit([&](const auto& spec) { return build(e, spec, style); }, e.spec);
}

}  // namespace quartic::report
