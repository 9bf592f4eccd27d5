// SPDX-License-Identifier: BSD-3-Clause
#include "report/kinds/key_table.hpp"

#include <cmath>
#include <string>

#include <fmt/format.h>

namespace quartic::report::detail {

std::string schema_number(double x) {
    // Small numbers in exponent form, with the fewest digits that read back: 1e-3, 2.5e-4.
    if (x != 0 && std::abs(x) < 0.01)
        for (int digits = 0; digits <= 17; ++digits)
            if (const std::string e = fmt::format("{:.{}e}", x, digits); std::stod(e) == x) {
                const auto at = e.find('e');
                return e.substr(0, at) + "e-" + std::to_string(std::stoi(e.substr(at + 2)));
            }
    std::string s = fmt::format("{}", x);
    // fmt writes 1e-09: drop the exponent's sign '+' and leading zeros.
    if (const auto e = s.find('e'); e != std::string::npos) {
        std::string mantissa = s.substr(0, e), exponent = s.substr(e + 1);
        const bool negative = exponent[0] == '-';
        exponent.erase(0, exponent.find_first_not_of("+-0"));
        return mantissa + "e" + (negative ? "-" : "") + exponent;
    }
    // Whole numbers with six or more trailing zeros read better as 1e7.
    const auto last = s.find_last_not_of('0');
    if (s.find('.') == std::string::npos && last != std::string::npos && s.size() - 1 - last >= 6)
        return fmt::format("{}e{}", s.substr(0, last + 1), s.size() - 1 - last);
    return s;
}

std::string bounds_text(const Bounds& b) {
    const bool has_lo = std::isfinite(b.lo), has_hi = std::isfinite(b.hi);
    const std::string lo = schema_number(b.lo), hi = schema_number(b.hi);
    if (has_lo && has_hi) {
        if (!b.lo_open && !b.hi_open) return fmt::format("{} to {}", lo, hi);
        if (b.lo_open && b.hi_open) return fmt::format("strictly between {} and {}", lo, hi);
        return fmt::format("{} {}, {} {}", b.lo_open ? "above" : "at least", lo,
                           b.hi_open ? "below" : "at most", hi);
    }
    if (has_lo) return fmt::format("{} {}", b.lo_open ? "above" : "at least", lo);
    if (has_hi) return fmt::format("{} {}", b.hi_open ? "below" : "at most", hi);
    return "finite";
}

std::string allowed_text(const std::string& bounds, std::string_view note) {
    if (bounds.empty()) return std::string(note);
    if (note.empty()) return bounds;
    return fmt::format("{}: {}", bounds, note);
}

std::string interval_text(Interval v) {
    return fmt::format("`[{}, {}]`", schema_number(v.lo), schema_number(v.hi));
}

std::string moments_text(const core::Vec3& v) {
    return fmt::format("`[{}, {}, {}]`", schema_number(v[0]), schema_number(v[1]),
                       schema_number(v[2]));
}

}  // namespace quartic::report::detail

namespace quartic::report {

std::string schema_table(const std::vector<SchemaRow>& rows) {
    std::string out = "| key | type | default | allowed |\n|---|---|---|---|\n";
    for (const SchemaRow& r : rows)
        out += fmt::format("| {} | {} | {} | {} |\n", r[0], r[1], r[2], r[3]);
    return out;
}

}  // namespace quartic::report
