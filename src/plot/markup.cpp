// SPDX-License-Identifier: BSD-3-Clause
#include "plot/markup.hpp"

#include <cctype>
#include <utility>

#include <fmt/format.h>
#include <pango/pango.h>

#include "plot/error.hpp"

namespace quartic::plot {

std::string escape_markup(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (char c : text) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '\'': out += "&apos;"; break;
        case '"': out += "&quot;"; break;
        default: out += c;
        }
    }
    return out;
}

namespace {
std::string raised(std::string_view markup, double rise_pt) {
    return fmt::format("<span rise='{:.2f}pt' size='smaller'>{}</span>", rise_pt, markup);
}
}  // namespace

std::string sup(std::string_view markup, double font_pt) { return raised(markup, 0.4 * font_pt); }

std::string sub(std::string_view markup, double font_pt) { return raised(markup, -0.2 * font_pt); }

std::string italic(std::string_view markup) { return fmt::format("<i>{}</i>", markup); }

std::string with_minus_signs(std::string_view text) {
    std::string out;
    out.reserve(text.size() + 8);
    for (std::size_t i = 0; i < text.size(); ++i) {
        const bool starts_number =
            text[i] == '-' && i + 1 < text.size() &&
            (std::isdigit(static_cast<unsigned char>(text[i + 1])) || text[i + 1] == '.');
        if (starts_number)
            out += minus_sign;
        else
            out += text[i];
    }
    return out;
}

std::optional<std::string> markup_error(std::string_view markup) {
    GError* error = nullptr;
    const gboolean ok = pango_parse_markup(markup.data(), static_cast<int>(markup.size()), 0,
                                           nullptr, nullptr, nullptr, &error);
    if (ok) return std::nullopt;
    std::string message = error ? error->message : "invalid markup";
    if (error) g_error_free(error);
    return message;
}

std::string plain_text(std::string_view markup) {
    char* text = nullptr;
    GError* error = nullptr;
    if (!pango_parse_markup(markup.data(), static_cast<int>(markup.size()), 0, nullptr, &text,
                            nullptr, &error)) {
        if (error) g_error_free(error);
        throw Error("plain_text: invalid markup");
    }
    // One line: runs of white space (a wrapped note's line breaks) become one space.
    std::string out;
    for (const char* c = text ? text : ""; *c; ++c) {
        const bool space = *c == ' ' || *c == '\n' || *c == '\t' || *c == '\r';
        if (!space)
            out += *c;
        else if (!out.empty() && out.back() != ' ')
            out += ' ';
    }
    g_free(text);
    if (!out.empty() && out.back() == ' ') out.pop_back();
    return out;
}

namespace {

// A letter of a script or of its base: any Unicode letter but a modifier letter (ᵀ is a
// superscript already).
bool script_letter(gunichar c) {
    return g_unichar_isalpha(c) && g_unichar_type(c) != G_UNICODE_MODIFIER_LETTER;
}
bool script_char(gunichar c) { return script_letter(c) || (c >= '0' && c <= '9'); }

// The code point at text[i] and where the next one starts; a byte that starts no valid
// UTF-8 sequence is a character of its own.
std::pair<gunichar, std::size_t> code_point(std::string_view text, std::size_t i) {
    const gunichar c = g_utf8_get_char_validated(text.data() + i, gssize(text.size() - i));
    if (c > 0x10FFFF) return {0xFFFD, i + 1};  // (gunichar) -1 or -2: not UTF-8
    return {c, std::size_t(g_utf8_next_char(text.data() + i) - text.data())};
}

struct ScriptAt {
    std::string_view text;
    std::size_t end = 0;  // where the text after the script begins
};

// The script that starts at text[i], just after its `_` or `^`: a braced group (nested
// braces kept) or a run of letters and digits; nullopt when none or empty.
std::optional<ScriptAt> script_at(std::string_view text, std::size_t i) {
    if (i < text.size() && text[i] == '{') {
        int depth = 0;
        for (std::size_t j = i; j < text.size(); ++j) {
            depth += text[j] == '{' ? 1 : text[j] == '}' ? -1 : 0;
            if (depth == 0)
                return j > i + 1 ? std::optional(ScriptAt{text.substr(i + 1, j - i - 1), j + 1})
                                 : std::nullopt;
        }
        return std::nullopt;  // unclosed: text as written
    }
    std::size_t j = i;
    while (j < text.size()) {
        const auto [c, next] = code_point(text, j);
        if (!script_char(c)) break;
        j = next;
    }
    return j > i ? std::optional(ScriptAt{text.substr(i, j - i), j}) : std::nullopt;
}

}  // namespace

std::vector<ScriptRun> script_runs(std::string_view text) {
    std::vector<ScriptRun> runs;
    const auto add = [&runs](std::string_view t, Script s) {
        if (!runs.empty() && runs.back().script == s)
            runs.back().text += t;
        else
            runs.push_back({std::string(t), s});
    };
    // What precedes position i: a character at all, not a space; a lone letter (the last
    // one a letter, the one before it no letter or digit), the base of a `_`.
    bool after_text = false, lone_letter = false, after_word = false;
    std::size_t i = 0;
    while (i < text.size()) {
        const char c = text[i];
        if ((c == '_' && lone_letter) || (c == '^' && after_text))
            if (const auto s = script_at(text, i + 1)) {
                add(s->text, c == '_' ? Script::sub : Script::sup);
                i = s->end;
                after_text = after_word = true;
                lone_letter = false;
                continue;
            }
        const auto [u, next] = code_point(text, i);
        add(text.substr(i, next - i), Script::none);
        lone_letter = script_letter(u) && !after_word;
        after_word = script_char(u);
        after_text = !g_unichar_isspace(u);
        i = next;
    }
    return runs;
}

}  // namespace quartic::plot
