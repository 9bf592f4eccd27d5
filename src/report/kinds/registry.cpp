// SPDX-License-Identifier: BSD-3-Clause
#include "report/kinds/registry.hpp"

#include <utility>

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

Work work(const ExperimentSpec& spec) {
    return std::visit([](const auto& s) { return work(s); }, spec);
}

std::vector<SchemaRow> kind_schema_rows(const ExperimentSpec& spec) {
    return std::visit([](const auto& s) { return schema_rows(s.keys()); }, spec);
}

}  // namespace quartic::report
