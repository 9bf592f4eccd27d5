// SPDX-License-Identifier: BSD-3-Clause
// The paper style file spells out exactly the built-in defaults, and every key in it is
// one set_style_value understands.
#include <catch2/catch.hpp>
#include <yaml-cpp/yaml.h>

#include <algorithm>

#include "plot/error.hpp"
#include "plot/style.hpp"

using namespace quartic::plot;

namespace {

const std::string style_file = std::string(QUARTIC_SOURCE_DIR) + "/templates/paper-style.yaml";

// Applies every leaf of the YAML file to `style`; returns the keys seen.
std::vector<std::string> apply(Style& style, const YAML::Node& node, const std::string& prefix) {
    std::vector<std::string> keys;
    for (const auto& kv : node) {
        const std::string key = prefix + kv.first.as<std::string>();
        if (kv.second.IsMap()) {
            auto sub = apply(style, kv.second, key + ".");
            keys.insert(keys.end(), sub.begin(), sub.end());
        } else if (kv.second.IsSequence()) {
            set_style_list(style, key, kv.second.as<std::vector<std::string>>());
        } else {
            set_style_value(style, key, kv.second.as<std::string>());
            keys.push_back(key);
        }
    }
    return keys;
}

}  // namespace

TEST_CASE("paper-style.yaml equals the defaults and names every key", "[style]") {
    Style from_file;
    from_file.font.family = "changed";
    from_file.axes.grid = false;
    from_file.cycle.clear();
    auto keys = apply(from_file, YAML::LoadFile(style_file), "");
    const Style defaults;
    CHECK(from_file == defaults);
    std::sort(keys.begin(), keys.end());
    auto all = style_keys();
    std::sort(all.begin(), all.end());
    CHECK(keys == all);
}

TEST_CASE("set_style_value parses each kind of field", "[style]") {
    Style s;
    set_style_value(s, "font.title", "12.5");
    CHECK(s.font.title == 12.5);
    set_style_value(s, "axes.grid", "false");
    CHECK_FALSE(s.axes.grid);
    set_style_value(s, "axes.tick_direction", "in");
    CHECK(s.axes.tick_direction == TickDirection::in);
    set_style_value(s, "legend.edge", "#102030");
    CHECK(s.legend.edge == rgb(0x102030));
    set_style_value(s, "font.family", "DejaVu Sans");
    CHECK(s.font.family == "DejaVu Sans");
    set_style_list(s, "cycle", {"#000000", "red"});
    CHECK(s.cycle == std::vector<Color>{rgb(0), parse_color("red")});
}

TEST_CASE("set_style_value names the key in every refusal", "[style]") {
    Style s;
    CHECK_THROWS_WITH(set_style_value(s, "font.colour", "1"), Catch::Contains("font.colour"));
    CHECK_THROWS_WITH(set_style_value(s, "font.title", "big"), Catch::Contains("font.title"));
    CHECK_THROWS_AS(set_style_value(s, "font.title", "-1"), Error);
    CHECK_THROWS_AS(set_style_value(s, "font.title", "nan"), Error);
    CHECK_THROWS_AS(set_style_value(s, "font.title", "12pt"), Error);
    CHECK_THROWS_WITH(set_style_value(s, "axes.grid", "yes"), Catch::Contains("axes.grid"));
    CHECK_THROWS_AS(set_style_value(s, "axes.tick_direction", "up"), Error);
    CHECK_THROWS_WITH(set_style_value(s, "axes.edge", "#12"), Catch::Contains("axes.edge"));
    CHECK_THROWS_AS(set_style_value(s, "cycle", "#000000"), Error);
    CHECK_THROWS_AS(set_style_list(s, "cycle", {}), Error);
    CHECK_THROWS_AS(set_style_list(s, "font", {"a"}), Error);
    const Style defaults;
    CHECK(s == defaults);  // nothing changed by a refused value
}

TEST_CASE("font_available knows the installed DejaVu families only", "[style]") {
    CHECK(font_available("DejaVu Serif"));
    CHECK(font_available("dejavu serif"));
    CHECK(font_available("DejaVu Sans Mono"));
    CHECK_FALSE(font_available("No Such Font Family"));
    const Style defaults;
    CHECK(font_available(defaults.font.family));
}
