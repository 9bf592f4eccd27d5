// SPDX-License-Identifier: BSD-3-Clause
#include "report/kinds/readers.hpp"

#include <algorithm>
#include <tuple>

#include <fmt/ranges.h>

namespace quartic::report::detail {

Interval read_interval(MapReader& top, std::string_view key, Interval fallback, const Bounds& b) {
    const auto v = top.pair(key, {fallback.lo, fallback.hi}, {"min", "max"}, b, true);
    return {v[0], v[1]};
}

int read_count(MapReader& top, std::string_view key, int fallback, const Bounds& b) {
    return static_cast<int>(top.integer(key, fallback, b));
}

bool read_flag(MapReader& r, std::string_view key, bool fallback) {
    const auto f = r.field(key);
    if (!f) return fallback;
    if (!f->node->is_scalar() || scalar_kind(*f->node) != ScalarKind::boolean) {
        r.diagnostics().error(f->at, fmt::format("expected {} to be true or false, got {}",
                                                 f->subject, describe(*f->node)));
        return fallback;
    }
    return f->node->text[0] == 't' || f->node->text[0] == 'T';
}

std::optional<core::Vec3> read_vec3(MapReader& r, std::string_view key,
                                    const std::vector<std::string>& names, const Bounds& b) {
    const auto f = r.field(key);
    if (!f) return std::nullopt;
    const auto v = read_numbers(*f, names, b, false, r.diagnostics());
    if (!v) return std::nullopt;
    return core::Vec3{(*v)[0], (*v)[1], (*v)[2]};
}

std::optional<core::Vec3> read_moments(MapReader& r, std::string_view key, bool sorted) {
    const auto I = read_vec3(r, key, {"I1", "I2", "I3"}, Bounds::above(0));
    if (I && sorted && !((*I)[0] > (*I)[1] && (*I)[1] > (*I)[2])) {
        const auto f = r.field(key);
        r.diagnostics().error(
            f->at, fmt::format("expected {} to be decreasing [I1 > I2 > I3] (the principal order "
                               "of the normalized form), got [{}, {}, {}]",
                               f->subject, (*I)[0], (*I)[1], (*I)[2]));
        return std::nullopt;
    }
    if (I) {
        if (const auto broken = core::triangle_violation(*I)) {
            const auto f = r.field(key);
            r.diagnostics().error(
                f->at, fmt::format("expected {} to be moments a body can have (each at most the "
                                   "sum of the other two), got [{}, {}, {}]: {}",
                                   f->subject, (*I)[0], (*I)[1], (*I)[2], *broken));
            return std::nullopt;
        }
    }
    return I;
}

std::optional<std::string> read_choice(MapReader& r, std::string_view key,
                                       const std::vector<std::string>& names, bool required) {
    const std::string list = fmt::format("one of {}", fmt::join(names, ", "));
    const auto f = required ? r.required(key, list) : r.field(key);
    if (!f) return std::nullopt;
    const auto text = read_text(*f, r.diagnostics());
    if (!text) return std::nullopt;
    if (std::find(names.begin(), names.end(), *text) != names.end()) return text;
    const auto near = closest_name(*text, names);
    r.diagnostics().error(f->at,
                          fmt::format("expected {} to be {}, got '{}'{}", f->subject, list, *text,
                                      near ? fmt::format(" (did you mean '{}'?)", *near) : ""));
    return std::nullopt;
}

std::optional<std::vector<std::size_t>> read_choice_list(MapReader& top, std::string_view key,
                                                         const std::vector<std::string>& names,
                                                         std::string_view noun, std::size_t least,
                                                         std::size_t most) {
    const auto f = top.field(key);
    if (!f) return std::nullopt;
    const std::size_t n = f->node->items.size();
    if (!f->node->is_sequence() || n < least || n > most) {
        top.diagnostics().error(
            f->at, fmt::format("expected {} to be a list of {} {} {} of {}, got {}", f->subject,
                               least, most == least + 1 ? "or" : "to", most, fmt::join(names, ", "),
                               describe(*f->node)));
        return std::nullopt;
    }
    const std::string one_of = names.size() == 2 ? fmt::format("{} or {}", names[0], names[1])
                                                 : fmt::format("one of {}", fmt::join(names, ", "));
    std::vector<std::size_t> out;
    for (const YamlNode& item : f->node->items) {
        const Field element{&item, item.position, fmt::format("a {} of {}", noun, f->subject)};
        const auto text = read_text(element, top.diagnostics());
        if (!text) return std::nullopt;
        const auto it = std::find(names.begin(), names.end(), *text);
        if (it == names.end()) {
            const auto near = closest_name(*text, names);
            top.diagnostics().error(
                item.position,
                fmt::format("expected {} to be {}, got '{}'{}", element.subject, one_of, *text,
                            near ? fmt::format(" (did you mean '{}'?)", *near) : ""));
            return std::nullopt;
        }
        const auto index = std::size_t(it - names.begin());
        if (std::find(out.begin(), out.end(), index) != out.end()) {
            top.diagnostics().error(item.position,
                                    fmt::format("expected {} to name each {} once, got '{}' twice",
                                                f->subject, noun, *text));
            return std::nullopt;
        }
        out.push_back(index);
    }
    return out;
}

std::vector<AnimationFormat> read_animation_formats(MapReader& top) {
    return read_choice_list(top, "animation", {"gif", "mp4"},
                            {AnimationFormat::gif, AnimationFormat::mp4}, "format", 0, 2)
        .value_or(std::vector<AnimationFormat>{});
}

void check_animation_sides(MapReader& top, const std::optional<AnimationPlan>& plan) {
    if (!plan) return;
    const OddSides odd = odd_mp4_sides(*plan);
    for (const auto& [key, value, bad] :
         {std::tuple<const char*, int, bool>{"animation_width", plan->width, odd.width},
          {"animation_height", plan->height, odd.height}}) {
        if (!bad) continue;
        top.diagnostics().error(top.has(key) ? top.field(key)->at : top.position(),
                                fmt::format("expected '{}' to be even for mp4 (H.264 in yuv420p "
                                            "halves the chroma planes), got {}",
                                            key, value));
    }
}

}  // namespace quartic::report::detail
