// SPDX-License-Identifier: BSD-3-Clause
// Lookups in a YamlNode and the meaning of its scalars (YAML 1.2 core schema, 10.3).
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>
#include <limits>

#include <fmt/format.h>

#include "report/yaml_tree.hpp"

namespace quartic::report {

const YamlEntry* YamlNode::find_entry(std::string_view key) const {
    for (const auto& e : entries)
        if (e.key == key) return &e;
    return nullptr;
}

const YamlNode* YamlNode::find(std::string_view key) const {
    const YamlEntry* e = find_entry(key);
    return e ? &e->value : nullptr;
}

namespace {

bool one_of(std::string_view s, std::initializer_list<std::string_view> words) {
    for (auto w : words)
        if (s == w) return true;
    return false;
}

std::size_t digits(std::string_view s, std::size_t i) {
    std::size_t n = 0;
    while (i + n < s.size() && s[i + n] >= '0' && s[i + n] <= '9') ++n;
    return n;
}

// [-+]? ( \. [0-9]+ | [0-9]+ ( \. [0-9]* )? ) ( [eE] [-+]? [0-9]+ )?
bool is_decimal(std::string_view s) {
    std::size_t i = (!s.empty() && (s[0] == '-' || s[0] == '+')) ? 1 : 0;
    const std::size_t whole = digits(s, i);
    i += whole;
    std::size_t fraction = 0;
    if (i < s.size() && s[i] == '.') {
        fraction = digits(s, i + 1);
        i += 1 + fraction;
    }
    if (whole == 0 && fraction == 0) return false;
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
        const std::size_t exponent = digits(s, i);
        if (exponent == 0) return false;
        i += exponent;
    }
    return i == s.size();
}

std::string shorten(const std::string& s) {
    constexpr std::size_t most = 40;
    if (s.size() <= most) return s;
    std::size_t cut = most;
    while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
    return s.substr(0, cut) + "...";
}

}  // namespace

std::optional<double> number_value(const YamlNode& node) {
    if (!node.is_scalar() || !node.plain) return std::nullopt;
    std::string_view s = node.text;
    const bool negative = !s.empty() && s[0] == '-';
    const std::string_view unsigned_part =
        (!s.empty() && (s[0] == '-' || s[0] == '+')) ? s.substr(1) : s;
    constexpr double inf = std::numeric_limits<double>::infinity();
    if (one_of(unsigned_part, {".inf", ".Inf", ".INF"})) return negative ? -inf : inf;
    if (one_of(s, {".nan", ".NaN", ".NAN"})) return std::numeric_limits<double>::quiet_NaN();
    if (!is_decimal(s)) return std::nullopt;
    if (s[0] == '+') s.remove_prefix(1);
    double value = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec == std::errc::result_out_of_range) {
        // strtod says which way: overflow gives ±inf (1e999), underflow the tiny value
        // or zero it rounds to (1e-999).
        return std::strtod(std::string(s).c_str(), nullptr);
    }
    if (ec != std::errc{} || end != s.data() + s.size()) return std::nullopt;
    return value;
}

ScalarKind scalar_kind(const YamlNode& node) {
    if (node.is_null()) return ScalarKind::null;
    if (node.plain && one_of(node.text, {"null", "Null", "NULL", "~"})) return ScalarKind::null;
    if (node.plain && one_of(node.text, {"true", "True", "TRUE", "false", "False", "FALSE"}))
        return ScalarKind::boolean;
    if (number_value(node)) return ScalarKind::number;
    return ScalarKind::text;
}

std::string describe(const YamlNode& node) {
    switch (node.type) {
    case YamlNode::Type::null: return "nothing";
    case YamlNode::Type::sequence: {
        const std::size_t n = node.items.size();
        if (n == 0) return "an empty list";
        return fmt::format("a list of {} item{}", n, n == 1 ? "" : "s");
    }
    case YamlNode::Type::mapping: return "a mapping";
    case YamlNode::Type::scalar: break;
    }
    switch (scalar_kind(node)) {
    case ScalarKind::null: return "nothing";
    case ScalarKind::boolean: return fmt::format("the boolean {}", node.text);
    case ScalarKind::number: return node.text;
    case ScalarKind::text: break;
    }
    if (!node.plain && number_value(YamlNode{YamlNode::Type::scalar, {}, node.text, true, {}, {}}))
        return fmt::format("the string \"{}\" (a number in quotes)", node.text);
    return fmt::format("the string '{}'", shorten(node.text));
}

}  // namespace quartic::report
