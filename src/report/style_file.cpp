// SPDX-License-Identifier: BSD-3-Clause
#include "report/style_file.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "plot/error.hpp"
#include "report/map_reader.hpp"
#include "report/yaml_tree.hpp"

namespace quartic::report {
namespace {

// "font.family" -> "font"; the groups are the key prefixes of plot::style_keys().
std::vector<std::string> known_keys(bool groups) {
    std::vector<std::string> out;
    for (const std::string& key : plot::style_keys()) {
        const auto dot = key.find('.');
        std::string name = groups ? key.substr(0, dot) : key;
        if (groups && dot == std::string::npos) continue;
        if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
    }
    return out;
}

std::string unknown_key_message(const std::string& key, const std::vector<std::string>& allowed) {
    if (auto near = closest_name(key, allowed))
        return fmt::format("expected a style key, got unknown key '{}' (did you mean '{}'?)", key,
                           *near);
    return fmt::format("expected a style key, got unknown key '{}'", key);
}

void apply_scalar(plot::Style& style, const std::string& key, const YamlNode& value,
                  Diagnostics& diag) {
    if (!value.is_scalar()) {
        diag.error(value.position,
                   fmt::format("expected a value for '{}', got {}", key, describe(value)));
        return;
    }
    try {
        plot::set_style_value(style, key, value.text);
    } catch (const plot::Error& e) {
        diag.error(value.position, fmt::format("expected a valid value for '{}', got {} ({})", key,
                                               describe(value), e.what()));
    }
}

void apply_cycle(plot::Style& style, const YamlNode& value, Diagnostics& diag) {
    std::vector<std::string> colours;
    for (const YamlNode& item : value.items) {
        if (!item.is_scalar()) {
            diag.error(item.position, fmt::format("expected a colour, got {}", describe(item)));
            return;
        }
        colours.push_back(item.text);
    }
    if (!value.is_sequence() || colours.empty()) {
        diag.error(value.position,
                   fmt::format("expected a list of colours for 'cycle', got {}", describe(value)));
        return;
    }
    try {
        plot::set_style_list(style, "cycle", colours);
    } catch (const plot::Error& e) {
        diag.error(value.position,
                   fmt::format("expected a list of colours for 'cycle' ({})", e.what()));
    }
}

void apply_group(plot::Style& style, const YamlEntry& group, Diagnostics& diag) {
    const std::vector<std::string> keys = known_keys(false);
    for (const YamlEntry& entry : group.value.entries) {
        const std::string key = group.key + "." + entry.key;
        if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
            std::vector<std::string> members;
            for (const std::string& k : keys)
                if (k.starts_with(group.key + "."))
                    members.push_back(k.substr(group.key.size() + 1));
            diag.error(entry.key_position, unknown_key_message(entry.key, members));
            continue;
        }
        apply_scalar(style, key, entry.value, diag);
    }
}

// The top-level keys of a style sheet: the groups, then background, text and cycle.
std::vector<std::string> top_keys() {
    std::vector<std::string> top = known_keys(true);
    top.insert(top.end(), {"background", "text", "cycle"});
    return top;
}

// `style:` may name any file. One whose root is not a mapping, or whose top-level keys
// are neither style keys nor near one (a misspelling gets its did-you-mean below), is
// refused as a whole, quoting nothing of it: neither its text nor its keys.
void check_is_style_sheet(const YamlNode& root, const std::vector<std::string>& top,
                          Diagnostics& diag) {
    const auto near_style_key = [&](const YamlEntry& e) {
        return closest_name(e.key, top).has_value();
    };
    if (root.is_mapping() && std::any_of(root.entries.begin(), root.entries.end(), near_style_key))
        return;
    const std::size_t n = root.entries.size();
    const std::string found =
        !root.is_mapping()
            ? std::string(root.is_scalar() ? "text" : describe(root))
            : fmt::format("a mapping of {} key{}, none of them a style key", n, n == 1 ? "" : "s");
    diag.error(root.position,
               fmt::format("expected a style sheet (a mapping of the style keys {}), got {}",
                           fmt::join(top, ", "), found));
    diag.throw_if_any();
}

}  // namespace

plot::Style load_style(const std::filesystem::path& file) {
    YamlReadOptions options;
    options.expected_root = "a mapping of style keys";
    options.quote_text = false;
    const YamlNode root = read_yaml_file(file, options);
    Diagnostics diag(file.string());
    plot::Style style;
    const std::vector<std::string> top = top_keys();
    check_is_style_sheet(root, top, diag);
    const std::vector<std::string> groups = known_keys(true);
    for (const YamlEntry& entry : root.entries) {
        if (entry.key == "cycle")
            apply_cycle(style, entry.value, diag);
        else if (std::find(groups.begin(), groups.end(), entry.key) != groups.end()) {
            if (entry.value.is_mapping())
                apply_group(style, entry, diag);
            else
                diag.error(entry.value.position,
                           fmt::format("expected a mapping under '{}', got {}", entry.key,
                                       describe(entry.value)));
        } else if (entry.key == "background" || entry.key == "text") {
            apply_scalar(style, entry.key, entry.value, diag);
        } else {
            diag.error(entry.key_position, unknown_key_message(entry.key, top));
        }
    }
    if (diag.empty() && !plot::font_available(style.font.family)) {
        const YamlNode* font = root.find("font");
        const YamlNode* family = font ? font->find("family") : nullptr;
        diag.error(family ? family->position : Position{},
                   fmt::format("expected a font family installed on this machine, got '{}'",
                               style.font.family));
    }
    diag.throw_if_any();
    return style;
}

}  // namespace quartic::report
