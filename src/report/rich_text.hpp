// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The text the user writes in a title, a caption or a metric's name, for the pages that show
// it: TeX's scripts (Ω_L, e^{Ω0 τ}, c_n; plot::script_runs) set as sub- and superscripts, and
// the paper's equation labels (`eq. (spectral_sep)`, `eq:spectral_sep`) named by the numbers
// the paper gives them. The HTML page and the report PDF's captions read it alike.
#include <string>
#include <string_view>

namespace quartic::report {

// A letter or digit of ASCII (what an equation label and a name safe in a URL are made of).
bool ascii_alnum(char c);

// `text` with each equation label the paper numbers named by its number, "Eq. (7)".
std::string named_equations(std::string_view text);

// The text as HTML: escaped, scripts in <sub> and <sup>, equations named.
std::string html_rich_text(std::string_view text);

// The text as Pango markup for a font of font_pt points: escaped, scripts in plot::sub and
// plot::sup spans, equations named.
std::string pango_rich_text(std::string_view text, double font_pt);

}  // namespace quartic::report
