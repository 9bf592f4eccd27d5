// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Checks on the raw text of a YAML file before it is parsed, and the mapping from
// yaml-cpp's marks (0-based, columns in bytes) to 1-based character positions.
// Internal to yaml_tree.cpp; exposed for its tests.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "report/diagnostics.hpp"

namespace quartic::report::detail {

// Line starts of a text, to turn byte offsets into line:column (columns count UTF-8
// characters, 1-based). A leading byte-order mark is not a column.
class LineIndex {
public:
    explicit LineIndex(std::string_view text);
    Position at_offset(std::size_t offset) const;
    // yaml-cpp's mark: 0-based line, 0-based column in bytes.
    Position at_mark(int line, int byte_column) const;
    // The byte offset of such a mark (the text's size when it lies beyond).
    std::size_t offset_of_mark(int line, int byte_column) const;

private:
    std::string_view text_;
    std::vector<std::size_t> starts_;
};

// The first byte that is not YAML text: NUL or another control character (tab, LF, CR
// are text), or a byte sequence that is not UTF-8 (overlong forms and surrogates
// included).
struct BinaryByte {
    std::size_t offset = 0;
    std::string what;  // "byte 0x00", "invalid UTF-8 byte 0xff"
};
std::optional<BinaryByte> find_binary(std::string_view text);

// Offsets of tab characters in the leading whitespace of a line that has content.
std::vector<std::size_t> indentation_tabs(std::string_view text);

// Whether a quoted scalar opening at `open` ('"' or '\'') has its closing quote.
// yaml-cpp 0.7.0 accepts a quoted string left open up to a final line break, taking
// the rest of the file as its content. True when text[open] is not a quote.
bool quote_is_closed(std::string_view text, std::size_t open);

// Nothing but spaces and line breaks (after a byte-order mark).
bool is_blank(std::string_view text);

}  // namespace quartic::report::detail
