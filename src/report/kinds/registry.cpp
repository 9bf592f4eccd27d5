// SPDX-License-Identifier: BSD-3-Clause
#include "report/kinds/registry.hpp"

#include <algorithm>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include <fmt/format.h>

#include "report/experiment.hpp"

namespace quartic::report {
namespace {

template <std::size_t... I>
std::vector<std::string> names_of(std::index_sequence<I...>) {
    return {std::string(std::variant_alternative_t<I, ExperimentSpec>::name)...};
}

// Every alternative is a complete kind (kind.hpp).
template <std::size_t... I>
constexpr bool all_kinds(std::index_sequence<I...>) {
    return (FigureKind<std::variant_alternative_t<I, ExperimentSpec>> && ...);
}
constexpr auto alternatives = std::make_index_sequence<std::variant_size_v<ExperimentSpec>>{};
static_assert(all_kinds(alternatives),
              "every kind of ExperimentSpec needs name, default_size, keys(), read_spec and work");

template <std::size_t... I>
std::vector<std::string> animated_names_of(std::index_sequence<I...>) {
    std::vector<std::string> names;
    ((Animates<std::variant_alternative_t<I, ExperimentSpec>>
          ? void(names.emplace_back(std::variant_alternative_t<I, ExperimentSpec>::name))
          : void()),
     ...);
    return names;
}

template <std::size_t... I>
std::optional<ExperimentSpec> spec_named(std::string_view name, std::index_sequence<I...>) {
    std::optional<ExperimentSpec> spec;
    ((std::variant_alternative_t<I, ExperimentSpec>::name == name
          ? void(spec.emplace(std::in_place_index<I>))
          : void()),
     ...);
    return spec;
}

}  // namespace

const std::vector<std::string>& kind_names() {
    static const std::vector<std::string> names = names_of(alternatives);
    return names;
}

const std::vector<std::string>& animated_kind_names() {
    static const std::vector<std::string> names = animated_names_of(alternatives);
    return names;
}

std::string_view kind_name(const ExperimentSpec& spec) {
    return std::visit([](const auto& s) -> std::string_view { return s.name; }, spec);
}

std::optional<ExperimentSpec> default_spec(std::string_view name) {
    return spec_named(name, alternatives);
}

FigureSize default_size(const ExperimentSpec& spec) {
    return std::visit([](const auto& s) { return s.default_size; }, spec);
}

void read_spec(MapReader& top, ExperimentSpec& spec) {
    std::visit(
        [&](auto& s) {
            allow_keys(top, s.keys());
            read_spec(top, s);
        },
        spec);
}

Work estimate_work(const ExperimentSpec& spec, const FigureSettings& figure) {
    return std::visit([&](const auto& s) { return work(s, figure); }, spec);
}

std::vector<SchemaRow> kind_schema_rows(const ExperimentSpec& spec) {
    return std::visit([](const auto& s) { return schema_rows(s.keys()); }, spec);
}

namespace {

// What any kind's plan needs of the writers (animation.hpp, odd_mp4_sides).
void check_writable(const Experiment& e, const std::optional<AnimationPlan>& plan) {
    if (plan && odd_mp4_sides(*plan).any())
        throw std::invalid_argument(
            fmt::format("mp4 needs even animation sides, but {} asks for {} x {} pixels",
                        e.file.string(), plan->width, plan->height));
}

}  // namespace

std::optional<AnimationPlan> animation_info(const Experiment& e) {
    return std::visit(
        [](const auto& s) -> std::optional<AnimationPlan> {
            if constexpr (Animates<std::decay_t<decltype(s)>>)
                return animation(s);
            else
                return std::nullopt;
        },
        e.spec);
}

int animation_frame_count(const Experiment& e) {
    const auto plan = animation_info(e);
    return plan ? plan->frames : 0;
}

std::vector<std::string> animation_names(const Experiment& e) {
    std::vector<std::string> names;
    if (const auto plan = animation_info(e))
        for (AnimationFormat f : plan->formats)
            names.push_back(e.name + "." + std::string(to_string(f)));
    return names;
}

void set_animation(Experiment& e, const std::vector<AnimationFormat>& formats) {
    std::visit(
        [&](auto& spec) {
            using Spec = std::decay_t<decltype(spec)>;
            if constexpr (Animates<Spec>) {
                Spec asked = spec;
                set_animation(asked, formats);
                check_writable(e, animation(std::as_const(asked)));
                spec = std::move(asked);
            }
        },
        e.spec);
}

}  // namespace quartic::report
