// SPDX-License-Identifier: BSD-3-Clause
#include "plot/markup.hpp"

#include <cctype>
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

}  // namespace quartic::plot
