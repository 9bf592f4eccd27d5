// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A small YAML tree that keeps the position of every node and key, read with
// yaml-cpp's event parser so that nothing it lets through unnoticed passes here:
// duplicate keys, anchors and aliases (alias bombs), explicit tags, nesting deeper than
// a limit, tabs in indentation, binary data, oversized files, more than one document.
// yaml-cpp itself stays inside yaml_tree.cpp.
//
//   YamlNode root = read_yaml_file("figures/validation.yaml");  // throws InputError
//   if (const YamlNode* k = root.find("kind")) ...
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "report/diagnostics.hpp"

namespace quartic::report {

struct YamlEntry;

struct YamlNode {
    enum class Type { null, scalar, sequence, mapping };

    Type type = Type::null;
    Position position;               // where the node starts (for a null value: the next token)
    std::string text;                // scalar content
    bool plain = true;               // scalar written without quotes (and not a block scalar)
    std::vector<YamlNode> items;     // sequence
    std::vector<YamlEntry> entries;  // mapping, in file order, keys unique

    bool is_null() const { return type == Type::null; }
    bool is_scalar() const { return type == Type::scalar; }
    bool is_sequence() const { return type == Type::sequence; }
    bool is_mapping() const { return type == Type::mapping; }

    // The value under `key` in a mapping (nullptr when absent or not a mapping).
    const YamlNode* find(std::string_view key) const;
    const YamlEntry* find_entry(std::string_view key) const;
};

struct YamlEntry {
    std::string key;
    Position key_position;
    YamlNode value;
};

// What a scalar means under YAML 1.2's core schema, as far as we use it.
enum class ScalarKind { null, boolean, number, text };
ScalarKind scalar_kind(const YamlNode& node);
// The value of a plain number scalar: decimal or scientific, .inf/.nan (non-finite),
// out-of-range literals such as 1e999 (±inf). nullopt for anything else, including
// quoted text.
std::optional<double> number_value(const YamlNode& node);
// How a node reads in a message: "nothing", "0.5", ".nan", "true", "the string 'abc'",
// "a list of 3 items", "a mapping".
std::string describe(const YamlNode& node);

struct YamlReadOptions {
    std::uintmax_t max_bytes = std::uintmax_t{1} << 20;  // files are at most 1 MiB
    int max_depth = 64;                                  // nesting levels of lists and mappings
    std::size_t max_errors = 20;                         // diagnostics per file
    // What the document must be, for the "empty file" messages.
    std::string expected_root = "a YAML mapping";
    // false: messages say what they found without quoting the file's text (its keys,
    // values, anchors, tags), for a file the reader was pointed to and that may not be
    // YAML at all (a style sheet's path names any file).
    bool quote_text = true;
};

// Parses one document from text; `file` names the source in diagnostics. Throws
// InputError with every diagnostic found (all of them, up to the cap).
YamlNode parse_yaml(std::string_view text, const std::string& file,
                    const YamlReadOptions& options = {});

// Checks the path (exists, regular file, size) and reads its bytes; throws InputError.
std::string read_yaml_text(const std::filesystem::path& path, const YamlReadOptions& options = {});

// Reads standard input to its end, at most options.max_bytes of it; `name` names it in
// diagnostics. Throws InputError.
std::string read_yaml_stdin(const std::string& name, const YamlReadOptions& options = {});

// read_yaml_text, then parse_yaml.
YamlNode read_yaml_file(const std::filesystem::path& path, const YamlReadOptions& options = {});

}  // namespace quartic::report
