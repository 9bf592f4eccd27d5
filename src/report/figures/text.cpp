// SPDX-License-Identifier: BSD-3-Clause
#include "report/figures/text.hpp"

#include <cmath>

#include <fmt/format.h>

#include "plot/markup.hpp"

namespace quartic::report::detail {

namespace {

// "⁻¹²" for -12: Unicode superscripts, which DejaVu Serif covers.
std::string superscript(int n) {
    static const char* digits[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
    std::string s = n < 0 ? "⁻" : "";
    for (char c : std::to_string(std::abs(n))) s += digits[c - '0'];
    return s;
}

}  // namespace

std::string number_text(double x, bool plus_sign) {
    if (x == 0) return "0";
    std::string s = fmt::format("{}", std::abs(x));  // the shortest text that reads back as x
    if (const auto e = s.find('e'); e != std::string::npos) {
        const std::string mantissa = s.substr(0, e);
        const int exponent = std::stoi(s.substr(e + 1));
        s = (mantissa == "1" ? "" : mantissa + "×") + "10" + superscript(exponent);
    }
    if (x < 0) return plot::minus_sign + s;
    return plus_sign ? "+" + s : s;
}

std::string sign_text(int s) { return s > 0 ? "+1" : s < 0 ? plot::minus_sign + "1" : "0"; }

std::string archetype_text(core::Archetype a) {
    return fmt::format("({}, {})", sign_text(a.sigma), sign_text(a.gamma));
}

std::string symbol(const std::string& name, bool markup) {
    return markup ? plot::italic(name) : name;
}

std::string indexed(const std::string& name, int index, bool markup, double font_pt) {
    static const char* subscripts[] = {"₀", "₁", "₂", "₃", "₄", "₅", "₆", "₇", "₈", "₉"};
    if (markup) return plot::italic(name) + plot::sub(std::to_string(index), font_pt);
    return name + subscripts[index % 10];
}

std::string potential_text(const core::Quartic& u, bool backbone, bool markup, double font_pt) {
    if (backbone) return archetype_text(core::archetype_of(u));
    return fmt::format("{} = {}, {} = {}", indexed("c", 4, markup, font_pt), number_text(u.c4),
                       indexed("c", 2, markup, font_pt), number_text(u.c2));
}

}  // namespace quartic::report::detail
