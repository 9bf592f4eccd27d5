// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The text of titles, legends and metric names: numbers, signs, archetypes, symbols and
// potentials.
#include <string>

#include "core/taxonomy.hpp"

namespace quartic::report::detail {

// Text that is both valid Pango markup and plain Unicode (metric names, JSON) unless it
// says otherwise. Numbers are the shortest text that reads back as the double, with
// U+2212 for minus and ×10ⁿ for exponents:
//   number_text(-0.25) == "−0.25", number_text(0.5, true) == "+0.5",
//   number_text(0.4999999) == "0.4999999", number_text(-2.5e-8) == "−2.5×10⁻⁸",
//   number_text(1e-8) == "10⁻⁸".
std::string number_text(double x, bool plus_sign = false);
std::string sign_text(int s);                   // "+1", "−1", "0"
std::string archetype_text(core::Archetype a);  // "(+1, −1)"

// A symbol in italics for markup, plain for text: symbol("ε", true) == "<i>ε</i>".
std::string symbol(const std::string& name, bool markup);

// A symbol with a one-digit index: italic with a sub() span for markup drawn at font_pt
// points, "x₀" with a Unicode subscript for plain text.
std::string indexed(const std::string& name, int index, bool markup, double font_pt);

// "(+1, −1)" for a backbone potential, "c₄ = 0.5, c₂ = −1" for a physical one.
std::string potential_text(const core::Quartic& u, bool backbone, bool markup, double font_pt);

}  // namespace quartic::report::detail
