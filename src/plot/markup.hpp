// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Helpers for the Pango markup that every title, label, tick label and text accepts.
// Math is written with Unicode and spans, e.g.
//   "<i>σ</i> = " + minus_sign + "1"            σ = −1 in italics
//   "Ω" + sub("0", 10)                         Ω with a subscript 0 (or just "Ω₀")
//   "10" + sup(minus_sign + "3", 9)            10⁻³ for a 9 pt tick label
// sub/sup use <span rise=... size='smaller'>, never <sub>/<sup>, which Pango draws too
// large under a Cairo scale (docs/design.md §4).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace quartic::plot {

// U+2212 MINUS SIGN, UTF-8. Tick labels use it instead of the ASCII hyphen.
inline const std::string minus_sign = "\u2212";

// Escapes & < > ' " so that plain text can be used where markup is expected.
std::string escape_markup(std::string_view text);

// Superscript / subscript spans for text of the given font size (points); the rise is
// 0.4 em up, 0.2 em down.
std::string sup(std::string_view markup, double font_pt = 10);
std::string sub(std::string_view markup, double font_pt = 10);

// "<i>text</i>".
std::string italic(std::string_view markup);

// Replaces every ASCII '-' that starts a number ("-1", "-0.5", "(-1, +1)") with U+2212.
std::string with_minus_signs(std::string_view text);

// Why Pango rejects the markup, or nullopt when it is valid. The report layer can call
// this while validating an experiment, long before anything is drawn.
std::optional<std::string> markup_error(std::string_view markup);

// The text of markup on one line, without its tags and with its entities resolved
// ("<i>ε</i> = &lt;½&gt;" → "ε = <½>"; runs of white space become one space). Throws
// Error for markup Pango rejects.
std::string plain_text(std::string_view markup);

// Plain text (a caption, a metric's name) with sub- and superscripts written as TeX writes
// them, cut into runs on the line, below it and above it:
//   "Ω_L τ*", "|c_n|", "R_exactᵀ R_rk4"   a `_` after a lone letter: the letters and
//                                         digits that follow, lowered
//   "x_{n+1}", "e^{Ω0 τ}", "x^2"          braces: all they hold; `^` after any character
// A `_` inside a word ("single_well", a YAML name) or before nothing of the kind, an
// unclosed brace, and everything else are text as written; a script holds no script.
enum class Script { none, sub, sup };
struct ScriptRun {
    std::string text;
    Script script = Script::none;
    bool operator==(const ScriptRun&) const = default;
};
std::vector<ScriptRun> script_runs(std::string_view text);

}  // namespace quartic::plot
