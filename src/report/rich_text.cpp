// SPDX-License-Identifier: BSD-3-Clause
#include "report/rich_text.hpp"

#include <cstddef>
#include <optional>
#include <utility>

#include <fmt/format.h>

#include "plot/markup.hpp"

namespace quartic::report {
namespace {

// The paper's numbers of its labelled equations (in the order of its equation
// environments; the appendix's are left out), for the captions' `eq. (spectral_sep)` and
// `eq:spectral_sep`.
constexpr std::pair<std::string_view, int> paper_equations[] = {
    {"quartic_physical", 1},      {"unit_scaling", 2},
    {"quartic_backbone", 3},      {"roots_backbone", 5},
    {"spectral_osc", 6},          {"spectral_sep", 7},
    {"spectral_scale", 9},        {"spectral_params", 10},
    {"Dzhanibekov_period", 11},   {"C1C3", 12},
    {"jacobi_sols", 28},          {"proof_freq_sols", 34},
    {"proof_sep_transform", 35},  {"proof_sep_limit", 36},
    {"asym_euler", 37},           {"proof_space_class", 41},
    {"proof_space_modulus", 42},  {"simple_harmonic_sols", 45},
    {"unbound_harmonic_sols", 48}};

bool label_char(char c) { return ascii_alnum(c) || c == '_'; }

// The equation at text[i] written `eq. (LABEL)` or `eq:LABEL` (either case of the e) as
// the paper names it, "Eq. (7)", and its length; nullopt for anything else.
std::optional<std::pair<std::string, std::size_t>> equation_at(std::string_view text,
                                                               std::size_t i) {
    const std::string_view rest = text.substr(i);
    if (!rest.starts_with("eq") && !rest.starts_with("Eq")) return std::nullopt;
    const bool paren = rest.substr(2).starts_with(". (");
    if (!paren && !rest.substr(2).starts_with(":")) return std::nullopt;
    const std::size_t start = paren ? 5 : 3;
    std::size_t end = start;
    while (end < rest.size() && label_char(rest[end])) ++end;
    if (paren && (end >= rest.size() || rest[end] != ')')) return std::nullopt;
    const std::string_view label = rest.substr(start, end - start);
    for (const auto& [name, number] : paper_equations)
        if (name == label) return std::pair{fmt::format("Eq. ({})", number), end + (paren ? 1 : 0)};
    return std::nullopt;
}

// Each run of the text's scripts, escaped, wrapped by wrap(script, escaped run).
template <class Wrap>
std::string rich_text(std::string_view text, const Wrap& wrap) {
    std::string out;
    for (const plot::ScriptRun& run : plot::script_runs(named_equations(text)))
        out += wrap(run.script, plot::escape_markup(run.text));
    return out;
}

}  // namespace

bool ascii_alnum(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
}

std::string named_equations(std::string_view text) {
    std::string out;
    for (std::size_t i = 0; i < text.size();) {
        const bool word_start = i == 0 || !label_char(text[i - 1]);
        if (const auto eq = word_start ? equation_at(text, i) : std::nullopt) {
            out += eq->first;
            i += eq->second;
        } else {
            out += text[i++];
        }
    }
    return out;
}

// HTML shares XML's five escapes with Pango markup.
std::string html_rich_text(std::string_view text) {
    return rich_text(text, [](plot::Script script, const std::string& t) {
        return script == plot::Script::sub   ? "<sub>" + t + "</sub>"
               : script == plot::Script::sup ? "<sup>" + t + "</sup>"
                                             : t;
    });
}

std::string pango_rich_text(std::string_view text, double font_pt) {
    return rich_text(text, [font_pt](plot::Script script, const std::string& t) {
        return script == plot::Script::sub   ? plot::sub(t, font_pt)
               : script == plot::Script::sup ? plot::sup(t, font_pt)
                                             : t;
    });
}

}  // namespace quartic::report
