// SPDX-License-Identifier: BSD-3-Clause
#include "report/yaml_tree.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <system_error>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include <unistd.h>

#include <fmt/format.h>
#include <glib.h>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include "report/yaml_text.hpp"

namespace quartic::report {

namespace {

constexpr std::string_view unclosed_quote =
    "a quoted string that is not closed (it runs to the end of the file)";

// Thrown by the builder to end the parse early (too deep, too many errors, a second
// document); the reason is already in the diagnostics.
struct StopParse {};

// "tag:yaml.org,2002:float" is written "!!float" in the file.
std::string written_tag(const std::string& tag) {
    constexpr std::string_view core = "tag:yaml.org,2002:";
    if (tag.rfind(core, 0) == 0) return "!!" + tag.substr(core.size());
    return tag;
}

// A control character in a scalar's value (C0 but tab and line feed, DEL, C1), however
// it was written: raw bytes are refused before parsing, but escapes ("\0", "\x07", "\e",
// "\u0085") put them in the value.
std::optional<std::string> control_character(const std::string& value) {
    for (std::size_t i = 0; i < value.size(); ++i) {
        const auto c = static_cast<unsigned char>(value[i]);
        if ((c < 0x20 && c != '\t' && c != '\n') || c == 0x7F)
            return fmt::format("U+{:04X}", static_cast<unsigned>(c));
        if (c == 0xC2 && i + 1 < value.size()) {
            const auto next = static_cast<unsigned char>(value[i + 1]);
            if (next >= 0x80 && next <= 0x9F)
                return fmt::format("U+{:04X}", static_cast<unsigned>(next));
        }
    }
    // yaml-cpp decodes "\N" and "\_" to lone bytes 0x85 and 0xA0, which are not UTF-8.
    if (const auto bad = detail::find_binary(value)) return bad->what;
    return std::nullopt;
}

// The longest run of combining marks (Unicode Mn, Mc, Me) in valid UTF-8: shaping one
// cluster costs the square of its length (a title of a letter and 1e5 accents takes
// minutes), so a scalar holds at most the stream-safe 30 in a row (UAX #15; docs/design.md
// §3, "Costs").
constexpr std::size_t max_mark_run = 30;
std::size_t longest_mark_run(const std::string& value) {
    std::size_t run = 0, longest = 0;
    for (const char* p = value.data(); p < value.data() + value.size(); p = g_utf8_next_char(p)) {
        run = g_unichar_ismark(g_utf8_get_char(p)) ? run + 1 : 0;
        longest = std::max(longest, run);
    }
    return longest;
}

// The value as it may be shown: control characters as escapes, at most 40 characters.
std::string describe_scalar(const std::string& value) {
    std::string out = "'";
    for (std::size_t i = 0; i < value.size() && out.size() < 41; ++i) {
        const auto c = static_cast<unsigned char>(value[i]);
        const auto next = i + 1 < value.size() ? static_cast<unsigned char>(value[i + 1]) : 0;
        const bool invalid_utf8 = c >= 0x80 &&
                                  detail::find_binary(value.substr(i, 4)).has_value() &&
                                  detail::find_binary(value.substr(i, 4))->offset == 0;
        if (c == 0xC2 && next >= 0x80 && next <= 0x9F) {  // a C1 control
            out += fmt::format("\\u{:04x}", static_cast<unsigned>(next));
            ++i;
        } else if (c < 0x20 || c == 0x7F || invalid_utf8) {
            out += fmt::format("\\x{:02x}", static_cast<unsigned>(c));
        } else
            out += value[i];
    }
    return out + (out.size() >= 41 ? "...'" : "'");
}

// Builds a YamlNode tree from yaml-cpp's parse events, reporting what the tree must
// not contain. A stack of open containers; a mapping alternates key, value.
class TreeBuilder final : public YAML::EventHandler {
public:
    TreeBuilder(std::string_view text, const detail::LineIndex& lines, Diagnostics& diag,
                const YamlReadOptions& options)
        : text_(text),
          lines_(lines),
          diag_(diag),
          max_depth_(options.max_depth),
          quote_(options.quote_text) {}

    int documents() const { return documents_; }
    std::optional<YamlNode>& root() { return root_; }

    void OnDocumentStart(const YAML::Mark& mark) override {
        if (++documents_ > 1) {
            error(mark, "expected one YAML document, got a second one");
            throw StopParse{};
        }
    }
    void OnDocumentEnd() override {}

    void OnNull(const YAML::Mark& mark, YAML::anchor_t) override {
        add(YamlNode{YamlNode::Type::null, at(mark), {}, true, {}, {}});
    }
    void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
        const std::string name =
            anchor >= 1 && anchor <= anchors_.size() ? anchors_[anchor - 1] : "?";
        error(mark, fmt::format("expected plain values (no anchors or aliases), got {}",
                                quoted("an alias", "alias '*" + name + "'")));
        add(YamlNode{YamlNode::Type::null, at(mark), {}, true, {}, {}});
    }
    void OnAnchor(const YAML::Mark& mark, const std::string& name) override {
        anchors_.push_back(name);
        error(mark, fmt::format("expected plain values (no anchors or aliases), got {}",
                                quoted("an anchor", "anchor '&" + name + "'")));
    }
    void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t,
                  const std::string& value) override {
        check_tag(mark, tag);
        if (tag == "!" &&
            !detail::quote_is_closed(text_, lines_.offset_of_mark(mark.line, mark.column)))
            error(mark, fmt::format("expected valid YAML, got {}", unclosed_quote));
        if (const auto bad = control_character(value))
            error(mark, fmt::format("expected text without control characters, got {} in {}", *bad,
                                    quote_ ? describe_scalar(value) : "a value"));
        else if (const std::size_t marks = longest_mark_run(value); marks > max_mark_run)
            error(mark, fmt::format("expected text with at most {} combining marks in a row "
                                    "(stream-safe, Unicode UAX #15), got {}",
                                    max_mark_run, marks));
        add(YamlNode{YamlNode::Type::scalar, at(mark), value, tag == "?", {}, {}});
    }
    void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t,
                         YAML::EmitterStyle::value) override {
        open(mark, tag, YamlNode::Type::sequence);
    }
    void OnSequenceEnd() override { close(); }
    void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t,
                    YAML::EmitterStyle::value) override {
        open(mark, tag, YamlNode::Type::mapping);
    }
    void OnMapEnd() override { close(); }

private:
    struct Open {
        YamlNode node;
        std::optional<YamlNode> key;  // a mapping's key awaiting its value
        std::unordered_map<std::string, Position> seen;
    };

    Position at(const YAML::Mark& mark) const { return lines_.at_mark(mark.line, mark.column); }

    // `with_text` ("alias '*a'"), or `without` ("an alias") when the file's text is not
    // to be quoted.
    std::string quoted(std::string_view without, std::string with_text) const {
        return quote_ ? with_text : std::string(without);
    }

    void error(const YAML::Mark& mark, std::string message) {
        diag_.error(at(mark), std::move(message));
        if (diag_.full()) throw StopParse{};
    }

    void check_tag(const YAML::Mark& mark, const std::string& tag) {
        if (tag != "?" && tag != "!" && !tag.empty())
            error(mark, fmt::format("expected an untagged value, got {}",
                                    quoted("a tag", "tag '" + written_tag(tag) + "'")));
    }

    void open(const YAML::Mark& mark, const std::string& tag, YamlNode::Type type) {
        check_tag(mark, tag);
        if (static_cast<int>(stack_.size()) >= max_depth_) {
            error(mark, fmt::format("expected at most {} levels of nesting, got nesting deeper "
                                    "than {} levels",
                                    max_depth_, max_depth_));
            throw StopParse{};
        }
        Open o;
        o.node.type = type;
        o.node.position = at(mark);
        stack_.push_back(std::move(o));
    }

    void close() {
        YamlNode done = std::move(stack_.back().node);
        stack_.pop_back();
        add(std::move(done));
    }

    void add(YamlNode node) {
        if (stack_.empty()) {
            root_ = std::move(node);
            return;
        }
        Open& top = stack_.back();
        if (top.node.is_sequence()) {
            top.node.items.push_back(std::move(node));
        } else if (!top.key) {
            top.key = std::move(node);
        } else {
            add_entry(top, std::move(*top.key), std::move(node));
            top.key.reset();
        }
    }

    void add_entry(Open& map, YamlNode key, YamlNode value) {
        if (!key.is_scalar()) {
            diag_.error(key.position,
                        fmt::format("expected a key (a name), got {}", describe(key)));
            if (diag_.full()) throw StopParse{};
            return;
        }
        const auto [first, fresh] = map.seen.emplace(key.text, key.position);
        if (!fresh) {
            diag_.error(key.position,
                        fmt::format("expected each key once, got {} again (first given at "
                                    "line {})",
                                    quote_ ? "'" + key.text + "'" : "a key", first->second.line));
            if (diag_.full()) throw StopParse{};
            return;
        }
        map.node.entries.push_back({std::move(key.text), key.position, std::move(value)});
    }

    std::string_view text_;
    const detail::LineIndex& lines_;
    Diagnostics& diag_;
    int max_depth_;
    bool quote_;
    int documents_ = 0;
    std::vector<std::string> anchors_;
    std::vector<Open> stack_;
    std::optional<YamlNode> root_;
};

// yaml-cpp's parser messages, said as what was found.
std::string syntax_error(const std::string& msg, bool quote) {
    static const std::pair<std::string_view, std::string_view> said[] = {
        {"end of sequence flow not found", "a [ list that is not closed with ']'"},
        {"end of map flow not found", "a { mapping that is not closed with '}'"},
        {"end of map not found",
         "text where a key or the end of the mapping should be "
         "(check the indentation)"},
        {"end of sequence not found",
         "text where a '- ' item or the end of the list should be "
         "(check the indentation)"},
        {"unknown token", "a character that cannot start a value ('@' and '`' are reserved)"},
        {"illegal map value", "a ':' where no value can start (check the indentation)"},
        {"illegal map key", "a key where none can start"},
        {"illegal block entry",
         "a '- ' list item where none can start (check the "
         "indentation)"},
        {"illegal EOF in scalar", unclosed_quote},
        {"illegal flow end", "a ']' or '}' that closes nothing"},
        {"the referenced anchor is not defined", "an alias to an undefined anchor"},
    };
    for (const auto& [raw, text] : said)
        if (msg == raw) return fmt::format("expected valid YAML, got {}", text);
    return quote ? fmt::format("expected valid YAML, got a syntax error ({})", msg)
                 : std::string("expected valid YAML, got a syntax error");
}

void run_parser(std::string_view text, TreeBuilder& builder, const detail::LineIndex& lines,
                Diagnostics& diag, bool quote) {
    std::istringstream in{std::string(text)};
    try {
        YAML::Parser parser(in);
        // A second document is refused by the builder as soon as it starts.
        if (parser.HandleNextDocument(builder)) parser.HandleNextDocument(builder);
    } catch (const StopParse&) {
    } catch (const YAML::DeepRecursion& e) {
        // Its own message reads "bad file".
        diag.error(lines.at_mark(e.mark.line, e.mark.column),
                   fmt::format("expected at most {} levels of nesting, got nesting deeper than "
                               "{} levels",
                               e.depth() - 1, e.depth() - 1));
    } catch (const YAML::ParserException& e) {
        diag.error(lines.at_mark(e.mark.line, e.mark.column), syntax_error(e.msg, quote));
    }
}

// Refusals that need only the bytes; true when the text may be parsed.
bool check_text(std::string_view text, const detail::LineIndex& lines,
                const YamlReadOptions& options, Diagnostics& diag) {
    if (text.size() > options.max_bytes) {
        diag.error(
            fmt::format("expected a file of at most {} bytes (experiment files are at "
                        "most 1 MiB), got {} bytes",
                        options.max_bytes, text.size()));
        return false;
    }
    if (detail::is_blank(text)) {
        diag.error(fmt::format("expected {}, got an empty file", options.expected_root));
        return false;
    }
    if (const auto bad = detail::find_binary(text)) {
        diag.error(lines.at_offset(bad->offset),
                   fmt::format("expected YAML text (UTF-8), got binary data ({})", bad->what));
        return false;
    }
    for (const std::size_t tab : detail::indentation_tabs(text))
        diag.error(lines.at_offset(tab), "expected spaces for indentation, got a tab");
    return diag.empty();
}

}  // namespace

YamlNode parse_yaml(std::string_view text, const std::string& file,
                    const YamlReadOptions& options) {
    Diagnostics diag(file, options.max_errors);
    const detail::LineIndex lines(text);
    if (!check_text(text, lines, options, diag)) diag.throw_if_any();

    TreeBuilder builder(text, lines, diag, options);
    run_parser(text, builder, lines, diag, options.quote_text);
    diag.throw_if_any();
    if (builder.documents() == 0)
        diag.error(fmt::format("expected {}, got only comments (no YAML document)",
                               options.expected_root));
    diag.throw_if_any();
    return std::move(*builder.root());
}

std::string read_yaml_text(const std::filesystem::path& path, const YamlReadOptions& options) {
    namespace fs = std::filesystem;
    Diagnostics diag(path.string(), options.max_errors);
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (!fs::exists(status)) {
        diag.error("expected a YAML file, got no such file or directory");
    } else if (fs::is_directory(status)) {
        diag.error("expected a YAML file, got a directory");
    } else if (!fs::is_regular_file(status)) {
        diag.error("expected a YAML file, got a special file (not a regular file)");
    } else if (const auto size = fs::file_size(path, ec); !ec && size > options.max_bytes) {
        diag.error(
            fmt::format("expected a file of at most {} bytes (experiment files are at "
                        "most 1 MiB), got {} bytes",
                        options.max_bytes, size));
    }
    diag.throw_if_any();

    std::ifstream in(path, std::ios::binary);
    if (!in)
        diag.error(fmt::format("expected a readable file, got {}",
                               std::generic_category().message(errno)));
    diag.throw_if_any();
    // Read in blocks up to one past the limit (the file may have grown since its size
    // was checked), not into a buffer of the limit's size: zeroing 1 MiB per file costs
    // more than parsing one.
    std::string text;
    std::array<char, 1 << 16> block;
    while (text.size() <= options.max_bytes &&
           (in.read(block.data(), block.size()) || in.gcount() > 0))
        text.append(block.data(), static_cast<std::size_t>(in.gcount()));
    if (in.bad()) diag.error("expected a readable file, got an error reading it");
    diag.throw_if_any();
    return text;
}

std::string read_yaml_stdin(const std::string& name, const YamlReadOptions& options) {
    Diagnostics diag(name, options.max_errors);
    // Up to one byte past the limit, as read_yaml_text: a pipe has no size to check first.
    std::string text;
    std::array<char, 1 << 16> block;
    while (text.size() <= options.max_bytes) {
        const ssize_t n = ::read(STDIN_FILENO, block.data(), block.size());
        if (n == 0) break;
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            diag.error(fmt::format("expected readable standard input, got {}",
                                   std::generic_category().message(errno)));
            diag.throw_if_any();
        }
        text.append(block.data(), static_cast<std::size_t>(n));
    }
    if (text.size() > options.max_bytes)
        diag.error(
            fmt::format("expected at most {} bytes (experiment files are at most 1 MiB), "
                        "got more",
                        options.max_bytes));
    diag.throw_if_any();
    return text;
}

YamlNode read_yaml_file(const std::filesystem::path& path, const YamlReadOptions& options) {
    return parse_yaml(read_yaml_text(path, options), path.string(), options);
}

}  // namespace quartic::report
