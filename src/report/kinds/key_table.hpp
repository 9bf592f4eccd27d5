// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The key table of a figure kind: every top-level key its experiments accept, with the
// spec member it fills, its bounds and its note in templates/SCHEMA.md. One table reads
// the keys (read_keys) and writes the schema's rows (schema_rows), so the code, the
// schema and the starters cannot drift apart (tests/report/kinds/test_registry.cpp
// checks SCHEMA.md and every starter against it).
//
//   const KeyTable<WickSpec>& WickSpec::keys() {
//       static const KeyTable<WickSpec> table{
//           {"energy", &WickSpec::energy, Bounds::above_up_to(0, 1e6), "the amplitude² ε"},
//           {"samples", &WickSpec::samples, samples_bounds, "points per curve"}};
//       return table;
//   }
//
// The default of a key is the spec struct's own initializer: Spec{}.*member.
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/rigid_body.hpp"
#include "report/kinds/readers.hpp"
#include "report/map_reader.hpp"
#include "util/overloaded.hpp"

namespace quartic::report {

template <class Spec>
struct Key {
    // The member a key fills. Vec3 members are moments [I1, I2, I3], decreasing; an
    // optional number is absent unless given. monostate: a key the kind's own reader
    // reads (a list of cases, a mapping), documented by `type` and `fallback`.
    using Member = std::variant<std::monostate, double Spec::*, int Spec::*, long Spec::*,
                                bool Spec::*, std::string Spec::*, Interval Spec::*,
                                std::optional<double> Spec::*, core::Vec3 Spec::*>;

    std::string_view name;
    Member member;
    Bounds bounds = Bounds::any();
    std::string_view note{};      // the schema's "allowed" cell, after the bounds
    std::string_view type{};      // replaces the type the member implies
    std::string_view fallback{};  // replaces the default the member implies
};

template <class Spec>
using KeyTable = std::vector<Key<Spec>>;

// Declares every key of the table allowed, in the table's order (the order messages list
// known keys in).
template <class Spec>
void allow_keys(MapReader& top, const KeyTable<Spec>& keys) {
    for (const Key<Spec>& k : keys) top.allow(k.name);
}

// Reads every key of the table that has a member into spec, its initial values being the
// defaults; keys without a member are left to the caller.
template <class Spec>
void read_keys(MapReader& top, const KeyTable<Spec>& keys, Spec& spec) {
    allow_keys(top, keys);
    for (const Key<Spec>& k : keys) {
        std::visit(
            util::overloaded{
                [&](std::monostate) {},
                [&](double Spec::*m) { spec.*m = top.number(k.name, spec.*m, k.bounds); },
                [&](int Spec::*m) { spec.*m = detail::read_count(top, k.name, spec.*m, k.bounds); },
                [&](long Spec::*m) { spec.*m = top.integer(k.name, spec.*m, k.bounds); },
                [&](bool Spec::*m) { spec.*m = detail::read_flag(top, k.name, spec.*m); },
                [&](std::string Spec::*m) { spec.*m = top.text(k.name, spec.*m); },
                [&](Interval Spec::*m) {
                    spec.*m = detail::read_interval(top, k.name, spec.*m, k.bounds);
                },
                [&](std::optional<double> Spec::*m) {
                    spec.*m = top.optional_number(k.name, k.bounds);
                },
                [&](core::Vec3 Spec::*m) {
                    if (const auto I = detail::read_moments(top, k.name, true)) spec.*m = *I;
                },
            },
            k.member);
    }
}

// One row of a schema table: key, type, default, allowed.
using SchemaRow = std::array<std::string, 4>;

namespace detail {

// A number as the schema writes it: the shortest text that reads back, with a plain
// exponent (1e-9, 1e7): schema_number(1e-9) == "1e-9", schema_number(32768) == "32768".
std::string schema_number(double x);
// The bounds in words: "30 to 600", "above 0, at most 100", "at least 0, below 1".
std::string bounds_text(const Bounds& b);
// "<bounds>: <note>", either part alone when the other is empty.
std::string allowed_text(const std::string& bounds, std::string_view note);
std::string interval_text(Interval v);          // "`[-4, 4]`"
std::string moments_text(const core::Vec3& v);  // "`[8, 5, 3]`"

}  // namespace detail

template <class Spec>
SchemaRow schema_row(const Key<Spec>& k) {
    using namespace detail;
    static const Spec defaults{};
    const bool own_bounds = std::isfinite(k.bounds.lo) || std::isfinite(k.bounds.hi);
    const std::string bounds = own_bounds ? bounds_text(k.bounds) : std::string();
    const auto row = std::visit(
        util::overloaded{
            [&](std::monostate) {
                return SchemaRow{"", "", "", allowed_text("", k.note)};
            },
            [&](double Spec::*m) {
                return SchemaRow{"", "number", schema_number(defaults.*m),
                                 allowed_text(bounds, k.note)};
            },
            [&](int Spec::*m) {
                return SchemaRow{"", "integer", schema_number(defaults.*m),
                                 allowed_text(bounds, k.note)};
            },
            [&](long Spec::*m) {
                return SchemaRow{"", "integer", schema_number(double(defaults.*m)),
                                 allowed_text(bounds, k.note)};
            },
            [&](bool Spec::*m) {
                return SchemaRow{"", "boolean", defaults.*m ? "true" : "false",
                                 allowed_text("", k.note)};
            },
            [&](std::string Spec::*m) {
                const std::string& d = defaults.*m;
                return SchemaRow{"", "text", d.empty() ? "none" : d, allowed_text("", k.note)};
            },
            [&](Interval Spec::*m) {
                const std::string b =
                    own_bounds ? "min < max, each " + bounds : "finite, min < max";
                return SchemaRow{"", "`[min, max]`", interval_text(defaults.*m),
                                 allowed_text(b, k.note)};
            },
            [&](std::optional<double> Spec::*m) {
                const auto& d = defaults.*m;
                return SchemaRow{"", "number", d ? schema_number(*d) : "none",
                                 allowed_text(bounds, k.note)};
            },
            [&](core::Vec3 Spec::*m) {
                return SchemaRow{"", "`[I1, I2, I3]`", moments_text(defaults.*m),
                                 allowed_text("positive, decreasing", k.note)};
            },
        },
        k.member);
    return SchemaRow{fmt::format("`{}`", k.name), k.type.empty() ? row[1] : std::string(k.type),
                     k.fallback.empty() ? row[2] : std::string(k.fallback), row[3]};
}

// The rows as a Markdown table with the schema's header.
std::string schema_table(const std::vector<SchemaRow>& rows);

template <class Spec>
std::vector<SchemaRow> schema_rows(const KeyTable<Spec>& keys) {
    std::vector<SchemaRow> rows;
    for (const Key<Spec>& k : keys) rows.push_back(schema_row(k));
    return rows;
}

}  // namespace quartic::report
