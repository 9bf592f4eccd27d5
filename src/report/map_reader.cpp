// SPDX-License-Identifier: BSD-3-Clause
#include "report/map_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace quartic::report {

bool Bounds::contains(double x) const {
    const bool above_lo = lo_open ? x > lo : x >= lo;
    const bool below_hi = hi_open ? x < hi : x <= hi;
    return above_lo && below_hi;
}

std::string Bounds::describe(bool integer) const {
    const std::string_view a = integer ? "an integer" : "a number";
    const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
    if (has_lo && has_hi) {
        if (!lo_open && !hi_open) return fmt::format("{} from {} to {}", a, lo, hi);
        return fmt::format("{} {} {} and {} {}", a, lo_open ? "above" : "at least", lo,
                           hi_open ? "below" : "at most", hi);
    }
    if (has_lo) {
        if (lo == 0 && lo_open) return fmt::format("a positive {}", integer ? "integer" : "number");
        return fmt::format("{} {} {}", a, lo_open ? "above" : "at least", lo);
    }
    if (has_hi) return fmt::format("{} {} {}", a, hi_open ? "below" : "at most", hi);
    return integer ? "an integer" : "a finite number";
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
    // d[i][j]: distance between the first i characters of a and the first j of b.
    std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
    for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    }
    return d[a.size()][b.size()];
}

namespace {
std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}
}  // namespace

std::optional<std::string> closest_name(std::string_view name,
                                        const std::vector<std::string>& candidates) {
    const std::string key = lower(name);
    const std::size_t most = std::clamp<std::size_t>(key.size() / 3, 1, 3);
    std::optional<std::string> best;
    std::size_t best_distance = most + 1;
    for (const auto& c : candidates) {
        const std::size_t d = edit_distance(key, lower(c));
        if (d < best_distance) {
            best = c;
            best_distance = d;
        }
    }
    return best;
}

namespace {

void expected(const Field& f, std::string_view requirement, std::string_view found,
              Diagnostics& diag) {
    diag.error(f.at, fmt::format("expected {} to be {}, got {}", f.subject, requirement, found));
}

// A finite number from a plain scalar, or nullopt after reporting.
std::optional<double> finite_number(const Field& f, const Bounds& b, bool integer,
                                    Diagnostics& diag) {
    const auto value = number_value(*f.node);
    if (!value) {
        expected(f, b.describe(integer), describe(*f.node), diag);
        return std::nullopt;
    }
    if (!std::isfinite(*value)) {
        expected(f, integer ? "an integer" : "a finite number", f.node->text, diag);
        return std::nullopt;
    }
    return value;
}

}  // namespace

std::optional<double> read_number(const Field& f, const Bounds& b, Diagnostics& diag) {
    const auto value = finite_number(f, b, false, diag);
    if (value && !b.contains(*value)) {
        expected(f, b.describe(false), f.node->text, diag);
        return std::nullopt;
    }
    return value;
}

std::optional<long> read_integer(const Field& f, const Bounds& b, Diagnostics& diag) {
    const auto value = finite_number(f, b, true, diag);
    if (!value) return std::nullopt;
    if (std::trunc(*value) != *value || !b.contains(*value)) {
        expected(f, b.describe(true), f.node->text, diag);
        return std::nullopt;
    }
    return static_cast<long>(*value);
}

std::optional<int> read_sign(const Field& f, Diagnostics& diag) {
    const auto value = number_value(*f.node);
    if (!value || !(*value == -1 || *value == 0 || *value == 1)) {
        expected(f, "-1, 0 or 1", describe(*f.node), diag);
        return std::nullopt;
    }
    return static_cast<int>(*value);
}

std::optional<std::string> read_text(const Field& f, Diagnostics& diag) {
    if (!f.node->is_scalar() || scalar_kind(*f.node) == ScalarKind::null) {
        expected(f, "text", describe(*f.node), diag);
        return std::nullopt;
    }
    return f.node->text;
}

std::optional<std::vector<double>> read_numbers(const Field& f,
                                                const std::vector<std::string>& names,
                                                const Bounds& b, bool increasing,
                                                Diagnostics& diag) {
    const std::string shape =
        fmt::format("a list of {} numbers [{}]", names.size(), fmt::join(names, ", "));
    if (!f.node->is_sequence() || f.node->items.size() != names.size()) {
        expected(f, shape, describe(*f.node), diag);
        return std::nullopt;
    }
    std::vector<double> values;
    for (std::size_t i = 0; i < names.size(); ++i) {
        const YamlNode& item = f.node->items[i];
        const Field element{&item, item.position, fmt::format("the {} in {}", names[i], f.subject)};
        if (const auto v = read_number(element, b, diag)) values.push_back(*v);
    }
    if (values.size() != names.size()) return std::nullopt;
    if (increasing && !std::is_sorted(values.begin(), values.end(), std::less_equal<>{})) {
        expected(f, fmt::format("increasing [{}]", fmt::join(names, " < ")),
                 fmt::format("[{}]", fmt::join(values, ", ")), diag);
        return std::nullopt;
    }
    return values;
}

MapReader::MapReader(const YamlNode& map, Diagnostics& diag, std::string owner)
    : map_(map), diag_(diag), owner_(std::move(owner)) {}

void MapReader::allow(std::string_view key) {
    if (std::find(allowed_.begin(), allowed_.end(), key) == allowed_.end())
        allowed_.emplace_back(key);
}

bool MapReader::has(std::string_view key) const { return map_.find(key) != nullptr; }

Position MapReader::key_position(std::string_view key) const {
    const YamlEntry* e = map_.find_entry(key);
    return e ? e->key_position : map_.position;
}

std::string MapReader::subject(std::string_view key) const {
    if (owner_.empty()) return fmt::format("'{}'", key);
    return fmt::format("'{}' of {}", key, owner_);
}

std::optional<Field> MapReader::field(std::string_view key) {
    allow(key);
    const YamlEntry* e = map_.find_entry(key);
    if (!e) return std::nullopt;
    const Position at = e->value.is_null() ? e->key_position : e->value.position;
    return Field{&e->value, at, subject(key)};
}

std::optional<Field> MapReader::required(std::string_view key, std::string_view what) {
    auto f = field(key);
    if (!f) {
        const std::string where = owner_.empty() ? "" : fmt::format(" in {}", owner_);
        diag_.error(map_.position, fmt::format("expected key '{}' ({}){}, got a mapping without it",
                                               key, what, where));
    }
    return f;
}

double MapReader::number(std::string_view key, double fallback, const Bounds& b) {
    return optional_number(key, b).value_or(fallback);
}

std::optional<double> MapReader::optional_number(std::string_view key, const Bounds& b) {
    const auto f = field(key);
    return f ? read_number(*f, b, diag_) : std::nullopt;
}

std::optional<double> MapReader::required_number(std::string_view key, const Bounds& b) {
    const auto f = required(key, b.describe(false));
    return f ? read_number(*f, b, diag_) : std::nullopt;
}

long MapReader::integer(std::string_view key, long fallback, const Bounds& b) {
    const auto f = field(key);
    return f ? read_integer(*f, b, diag_).value_or(fallback) : fallback;
}

std::optional<int> MapReader::required_sign(std::string_view key) {
    const auto f = required(key, "-1, 0 or 1");
    return f ? read_sign(*f, diag_) : std::nullopt;
}

std::string MapReader::text(std::string_view key, std::string fallback) {
    const auto f = field(key);
    return f ? read_text(*f, diag_).value_or(std::move(fallback)) : fallback;
}

std::array<double, 2> MapReader::pair(std::string_view key, std::array<double, 2> fallback,
                                      const std::array<std::string, 2>& names, const Bounds& b,
                                      bool increasing) {
    const auto f = field(key);
    if (!f) return fallback;
    const auto v = read_numbers(*f, {names[0], names[1]}, b, increasing, diag_);
    return v ? std::array<double, 2>{(*v)[0], (*v)[1]} : fallback;
}

bool MapReader::reject_unknown(std::string_view what) {
    bool clean = true;
    for (const auto& e : map_.entries) {
        if (std::find(allowed_.begin(), allowed_.end(), e.key) != allowed_.end()) continue;
        clean = false;
        const auto near = closest_name(e.key, allowed_);
        const std::string hint = near ? fmt::format("did you mean '{}'?", *near)
                                      : fmt::format("known keys: {}", fmt::join(allowed_, ", "));
        diag_.error(e.key_position, fmt::format("expected a key of {}, got unknown key '{}' ({})",
                                                what, e.key, hint));
    }
    return clean;
}

}  // namespace quartic::report
