// SPDX-License-Identifier: BSD-3-Clause
#include "report/yaml_text.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace quartic::report::detail {

namespace {

constexpr std::string_view bom = "\xEF\xBB\xBF";

bool is_continuation(unsigned char c) { return (c & 0xC0) == 0x80; }

// Length of the UTF-8 sequence starting at text[i], or 0 when it is not valid UTF-8
// (RFC 3629, section 4: the well-formed byte sequences).
std::size_t utf8_length(std::string_view text, std::size_t i) {
    const auto byte = [&](std::size_t k) -> unsigned {
        return i + k < text.size() ? static_cast<unsigned char>(text[i + k]) : 0x100;
    };
    const unsigned c = byte(0);
    unsigned lo = 0x80, hi = 0xBF;  // the allowed range of the second byte
    std::size_t n = 0;
    if (c < 0x80) return 1;
    if (c >= 0xC2 && c <= 0xDF)
        n = 2;
    else if (c >= 0xE0 && c <= 0xEF) {
        n = 3;
        if (c == 0xE0) lo = 0xA0;  // overlong
        if (c == 0xED) hi = 0x9F;  // surrogates
    } else if (c >= 0xF0 && c <= 0xF4) {
        n = 4;
        if (c == 0xF0) lo = 0x90;  // overlong
        if (c == 0xF4) hi = 0x8F;  // above U+10FFFF
    } else {
        return 0;
    }
    if (byte(1) < lo || byte(1) > hi) return 0;
    for (std::size_t k = 2; k < n; ++k)
        if (byte(k) > 0xFF || !is_continuation(static_cast<unsigned char>(byte(k)))) return 0;
    return n;
}

bool is_control(unsigned char c) {
    return (c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F;
}

}  // namespace

LineIndex::LineIndex(std::string_view text) : text_(text) {
    starts_.push_back(text.substr(0, bom.size()) == bom ? bom.size() : 0);
    for (std::size_t i = 0; i < text.size(); ++i)
        if (text[i] == '\n') starts_.push_back(i + 1);
}

Position LineIndex::at_offset(std::size_t offset) const {
    const auto it = std::upper_bound(starts_.begin(), starts_.end(), offset);
    const auto line = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - starts_.begin(), 1));
    const std::size_t start = starts_[line - 1];
    int column = 1;
    for (std::size_t i = start; i < offset && i < text_.size(); ++i)
        if (!is_continuation(static_cast<unsigned char>(text_[i]))) ++column;
    return {static_cast<int>(line), column};
}

Position LineIndex::at_mark(int line, int byte_column) const {
    if (line < 0 || byte_column < 0) return {};
    const auto l = static_cast<std::size_t>(line);
    if (l >= starts_.size()) return {line + 1, byte_column + 1};
    return at_offset(starts_[l] + static_cast<std::size_t>(byte_column));
}

std::size_t LineIndex::offset_of_mark(int line, int byte_column) const {
    if (line < 0 || byte_column < 0 || static_cast<std::size_t>(line) >= starts_.size())
        return text_.size();
    return std::min(text_.size(), starts_[static_cast<std::size_t>(line)] +
                                      static_cast<std::size_t>(byte_column));
}

bool quote_is_closed(std::string_view text, std::size_t open) {
    if (open >= text.size()) return true;
    const char quote = text[open];
    if (quote != '"' && quote != '\'') return true;
    for (std::size_t i = open + 1; i < text.size(); ++i) {
        if (quote == '"' && text[i] == '\\') {
            ++i;  // an escape: the next character is content
        } else if (text[i] == quote) {
            if (quote == '\'' && i + 1 < text.size() && text[i + 1] == '\'') {
                ++i;  // '' is a quote inside a single-quoted string
            } else {
                return true;
            }
        }
    }
    return false;
}

std::optional<BinaryByte> find_binary(std::string_view text) {
    for (std::size_t i = 0; i < text.size();) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (is_control(c)) return BinaryByte{i, fmt::format("byte 0x{:02x}", c)};
        const std::size_t n = utf8_length(text, i);
        if (n == 0) return BinaryByte{i, fmt::format("invalid UTF-8 byte 0x{:02x}", c)};
        i += n;
    }
    return std::nullopt;
}

std::vector<std::size_t> indentation_tabs(std::string_view text) {
    std::vector<std::size_t> tabs;
    std::size_t i = 0;
    while (i < text.size()) {
        std::size_t end = text.find('\n', i);
        if (end == std::string_view::npos) end = text.size();
        const std::string_view line = text.substr(i, end - i);
        const std::size_t content = line.find_first_not_of(" \t\r");
        if (content != std::string_view::npos) {
            const std::size_t tab = line.substr(0, content).find('\t');
            if (tab != std::string_view::npos) tabs.push_back(i + tab);
        }
        i = end + 1;
    }
    return tabs;
}

bool is_blank(std::string_view text) {
    if (text.substr(0, bom.size()) == bom) text.remove_prefix(bom.size());
    return text.find_first_not_of(" \t\r\n") == std::string_view::npos;
}

}  // namespace quartic::report::detail
