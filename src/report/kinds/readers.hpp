// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Readers shared by the figure kinds for values beyond single numbers: ranges, counts,
// flags, triples, moments, choices and lists of mappings. Each reports into the reader's
// diagnostics where the value stands and carries on.
#include <cstddef>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "core/rigid_body.hpp"
#include "report/kinds/animation.hpp"
#include "report/map_reader.hpp"

namespace quartic::report {

struct Interval {
    double lo = 0;
    double hi = 0;
    friend bool operator==(Interval, Interval) = default;
};

namespace detail {

// The limits shared by several kinds (templates/SCHEMA.md).
inline const Bounds samples_bounds = Bounds::closed(2, 100000);
inline const Bounds markers_bounds = Bounds::closed(0, 10000);
inline const Bounds dt_bounds = Bounds::closed(1e-6, 0.1);

// A [min, max] range with min < max and both ends within b.
Interval read_interval(MapReader& top, std::string_view key, Interval fallback,
                       const Bounds& b = Bounds::any());
// A count (integer) within b.
int read_count(MapReader& top, std::string_view key, int fallback, const Bounds& b);

// true or false (YAML 1.2 core schema); the fallback when absent or wrong.
bool read_flag(MapReader& r, std::string_view key, bool fallback);

// A list of three numbers [names...] within b; nullopt when absent (not reported) or
// wrong (reported).
std::optional<core::Vec3> read_vec3(MapReader& r, std::string_view key,
                                    const std::vector<std::string>& names, const Bounds& b);

// Moments [I1, I2, I3], each positive; with `sorted`, strictly decreasing as well (the
// principal order of the paper's normalized form), reported at the key's value.
std::optional<core::Vec3> read_moments(MapReader& r, std::string_view key, bool sorted);

// One of `names`, with a did-you-mean suggestion for a near miss.
std::optional<std::string> read_choice(MapReader& r, std::string_view key,
                                       const std::vector<std::string>& names, bool required);

// Reads `key` as a list of least..most distinct names of `names` ("a list of 1 or 2 of
// time, spectrum"), each "a <noun> of 'key'" in messages: their indices in `names`, or
// nullopt when the key is absent or wrong (reported).
std::optional<std::vector<std::size_t>> read_choice_list(MapReader& top, std::string_view key,
                                                         const std::vector<std::string>& names,
                                                         std::string_view noun, std::size_t least,
                                                         std::size_t most);
// The same, giving values[i] for the name names[i] (an enum's members, say).
template <class T>
std::optional<std::vector<T>> read_choice_list(MapReader& top, std::string_view key,
                                               const std::vector<std::string>& names,
                                               std::initializer_list<T> values,
                                               std::string_view noun, std::size_t least,
                                               std::size_t most) {
    const auto picked = read_choice_list(top, key, names, noun, least, most);
    if (!picked) return std::nullopt;
    std::vector<T> out;
    for (std::size_t i : *picked) out.push_back(values.begin()[i]);
    return out;
}
// `animation`: a list of distinct formats, each gif or mp4; none when absent or wrong.
std::vector<AnimationFormat> read_animation_formats(MapReader& top);

// The writers' rule for a plan (animation.hpp, odd_mp4_sides), reported at the key of
// each odd side, `animation_width` or `animation_height`.
void check_animation_sides(MapReader& top, const std::optional<AnimationPlan>& plan);

// Reads `key` as a list of least..most mappings ("a list of 1 to 48 cases"), each through
// read(item, owner, diag) with owner "<noun> <i>"; returns the items that read well. An
// absent key is reported when `required`, else gives an empty list.
template <class Item, class Read>
std::vector<Item> read_items(MapReader& top, std::string_view key, std::string_view noun,
                             std::size_t least, std::size_t most, std::string_view example,
                             bool required, Read read) {
    std::vector<Item> items;
    const std::string shape = fmt::format("a list of {} to {} {}s", least, most, noun);
    const auto f = required ? top.required(key, shape) : top.field(key);
    if (!f) return items;
    const std::size_t n = f->node->items.size();
    if (!f->node->is_sequence() || n < least || n > most) {
        top.diagnostics().error(f->at, fmt::format("expected {} to be {}, got {}", f->subject,
                                                   shape, describe(*f->node)));
        return items;
    }
    for (std::size_t i = 0; i < n; ++i) {
        const YamlNode& item = f->node->items[i];
        const std::string owner = fmt::format("{} {}", noun, i + 1);
        if (!item.is_mapping()) {
            top.diagnostics().error(
                item.position, fmt::format("expected {} to be a mapping such as {}, got {}", owner,
                                           example, describe(item)));
        } else if (std::optional<Item> c = read(item, owner, top.diagnostics())) {
            items.push_back(std::move(*c));
        }
    }
    return items;
}

}  // namespace detail
}  // namespace quartic::report
