// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Typed reading of a YamlNode tree with precise diagnostics: required and optional keys
// with defaults, numbers (finite only), integers, ranges, fixed-length lists, and
// unknown keys with a did-you-mean suggestion. A wrong value is reported where it
// stands and the reader carries on, so one pass finds every error of a file.
//
//   MapReader top(root, diag);
//   int dpi = top.integer("dpi", 150, Bounds::closed(30, 600));
//   top.reject_unknown("an archetypes experiment");
//
// Messages read "expected 'dpi' to be an integer from 30 to 600, got 1200".
#include <array>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "report/diagnostics.hpp"
#include "report/yaml_tree.hpp"

namespace quartic::report {

// An interval of allowed numbers.
struct Bounds {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool lo_open = false;
    bool hi_open = false;

    static Bounds any() { return {}; }
    static Bounds closed(double lo, double hi) { return {lo, hi, false, false}; }
    static Bounds above(double lo) {
        return {lo, std::numeric_limits<double>::infinity(), true, false};
    }
    // lo < x <= hi
    static Bounds above_up_to(double lo, double hi) { return {lo, hi, true, false}; }

    bool contains(double x) const;
    // "a number from 30 to 600", "an integer at least 2", "a number above 0", ...
    std::string describe(bool integer) const;
};

// Optimal string alignment distance: insertions, deletions, substitutions and swaps
// of neighbouring characters each count one.
std::size_t edit_distance(std::string_view a, std::string_view b);
// The candidate closest to a misspelt name (ignoring case), when it is close enough to
// be a likely typo: at most one edit for short names, up to three for long ones.
std::optional<std::string> closest_name(std::string_view name,
                                        const std::vector<std::string>& candidates);

// A value to read: the node, where to point at it (a missing value points at its key),
// and how messages name it ("'dpi'", "'sigma' of case 3").
struct Field {
    const YamlNode* node = nullptr;
    Position at;
    std::string subject;
};

// Each reader reports into diag and returns nullopt when the value is wrong.
std::optional<double> read_number(const Field& f, const Bounds& b, Diagnostics& diag);
std::optional<long> read_integer(const Field& f, const Bounds& b, Diagnostics& diag);
// σ, γ ∈ {-1, 0, +1} (eq:quartic_backbone).
std::optional<int> read_sign(const Field& f, Diagnostics& diag);
std::optional<std::string> read_text(const Field& f, Diagnostics& diag);
// A list of exactly names.size() numbers, each within b; `increasing` asks for
// strictly increasing values (a [min, max] range).
std::optional<std::vector<double>> read_numbers(const Field& f,
                                                const std::vector<std::string>& names,
                                                const Bounds& b, bool increasing,
                                                Diagnostics& diag);

// The keys of one mapping. Every getter declares its key as allowed; reject_unknown
// then reports the keys nobody asked for. Getters with a fallback return it when the
// key is absent or its value is wrong (the error is then in the diagnostics).
class MapReader {
public:
    // owner names the mapping in messages ("case 3"); empty for the top level.
    MapReader(const YamlNode& map, Diagnostics& diag, std::string owner = {});

    void allow(std::string_view key);
    bool has(std::string_view key) const;
    // Where the key itself is written (the mapping's position when absent).
    Position key_position(std::string_view key) const;
    Position position() const { return map_.position; }
    Diagnostics& diagnostics() { return diag_; }
    std::string subject(std::string_view key) const;

    // The key's value, or nullopt when absent.
    std::optional<Field> field(std::string_view key);
    // As field(), reporting a missing key: "expected key 'cases' (what), got ...".
    std::optional<Field> required(std::string_view key, std::string_view what);

    double number(std::string_view key, double fallback, const Bounds& b);
    std::optional<double> optional_number(std::string_view key, const Bounds& b);
    std::optional<double> required_number(std::string_view key, const Bounds& b);
    long integer(std::string_view key, long fallback, const Bounds& b);
    std::optional<int> required_sign(std::string_view key);
    std::string text(std::string_view key, std::string fallback);
    std::array<double, 2> pair(std::string_view key, std::array<double, 2> fallback,
                               const std::array<std::string, 2>& names, const Bounds& b,
                               bool increasing);

    // Reports each undeclared key: "expected a key of <what>, got unknown key 'caes'
    // (did you mean 'cases'?)". Returns whether there was none.
    bool reject_unknown(std::string_view what);

private:
    const YamlNode& map_;
    Diagnostics& diag_;
    std::string owner_;
    std::vector<std::string> allowed_;
};

}  // namespace quartic::report
