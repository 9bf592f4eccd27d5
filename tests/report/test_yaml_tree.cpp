// SPDX-License-Identifier: BSD-3-Clause
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "report/yaml_text.hpp"
#include "report/yaml_tree.hpp"
#include "support.hpp"

using namespace quartic::report;
using quartic::report::test::TempDir;

namespace {

std::vector<Diagnostic> errors_of(std::string_view text, const YamlReadOptions& options = {}) {
    try {
        parse_yaml(text, "t.yaml", options);
    } catch (const InputError& e) {
        return e.diagnostics();
    }
    return {};
}

std::vector<Diagnostic> file_errors_of(const std::filesystem::path& path) {
    try {
        read_yaml_file(path);
    } catch (const InputError& e) {
        return e.diagnostics();
    }
    return {};
}

YamlNode scalar(std::string text, bool plain = true) {
    YamlNode n;
    n.type = YamlNode::Type::scalar;
    n.text = std::move(text);
    n.plain = plain;
    return n;
}

}  // namespace

TEST_CASE("the tree keeps every node with its 1-based position", "[yaml_tree]") {
    const YamlNode root = parse_yaml(
        "kind: validation\ncases:\n  - {sigma: 1, gamma: -1}\n"
        "  - label: \"two\"\n    sigma: 0\n",
        "t.yaml");
    REQUIRE(root.is_mapping());
    REQUIRE(root.entries.size() == 2);
    CHECK(root.entries[0].key == "kind");
    CHECK(root.entries[0].key_position == Position{1, 1});
    CHECK(root.entries[0].value.text == "validation");
    CHECK(root.entries[0].value.position == Position{1, 7});
    const YamlNode* cases = root.find("cases");
    REQUIRE(cases);
    REQUIRE(cases->is_sequence());
    REQUIRE(cases->items.size() == 2);
    CHECK(cases->position == Position{3, 3});
    const YamlNode& first = cases->items[0];
    CHECK(first.position == Position{3, 5});
    REQUIRE(first.find("gamma"));
    CHECK(first.find("gamma")->text == "-1");
    CHECK(first.find("gamma")->position == Position{3, 23});
    CHECK(first.find_entry("gamma")->key_position == Position{3, 16});
    const YamlNode& second = cases->items[1];
    CHECK(second.find("label")->text == "two");
    CHECK_FALSE(second.find("label")->plain);
    CHECK(second.find("sigma")->plain);
    CHECK(root.find("missing") == nullptr);
}

TEST_CASE("columns count characters, not bytes", "[yaml_tree]") {
    // "key: Ωσγ: x": the second ':' is the 9th character and the 12th byte.
    const auto errors = errors_of("title: \"Ωσγ\"\nkey: Ωσγ: x\n");
    REQUIRE(errors.size() == 1);
    CHECK(errors[0].position == Position{2, 9});
    const YamlNode root = parse_yaml("\xEF\xBB\xBFt: Ωσγ\nu: 1\n", "t.yaml");
    CHECK(root.find("t")->text == "Ωσγ");
    CHECK(root.find_entry("u")->key_position == Position{2, 1});
    CHECK(root.entries[0].key_position == Position{1, 1});  // the byte-order mark is no column
}

TEST_CASE("a duplicate key is an error at the second, naming the first's line", "[yaml_tree]") {
    const auto errors = errors_of("a: 1\nb: 2\na: 3\nc: {x: 1, x: 2}\n");
    REQUIRE(errors.size() == 2);
    CHECK(errors[0].position == Position{3, 1});
    CHECK(errors[0].message == "expected each key once, got 'a' again (first given at line 1)");
    CHECK(errors[1].position == Position{4, 11});
    CHECK(errors[1].message == "expected each key once, got 'x' again (first given at line 4)");
    CHECK(errors[0].to_string() ==
          "t.yaml:3:1: error: expected each key once, got 'a' again (first given at line 1)");
}

TEST_CASE("anchors, aliases and explicit tags are refused", "[yaml_tree]") {
    const auto errors = errors_of("a: &x [1, 2]\nb: *x\nc: !!str 5\nd: !mine 1\n");
    REQUIRE(errors.size() == 4);
    CHECK(errors[0].position == Position{1, 4});
    CHECK(errors[0].message == "expected plain values (no anchors or aliases), got anchor '&x'");
    CHECK(errors[1].position == Position{2, 4});
    CHECK(errors[1].message == "expected plain values (no anchors or aliases), got alias '*x'");
    CHECK(errors[2].message == "expected an untagged value, got tag '!!str'");
    CHECK(errors[3].message == "expected an untagged value, got tag '!mine'");
    // An alias to nothing is yaml-cpp's syntax error.
    const auto undefined = errors_of("a: *nothing\n");
    REQUIRE(undefined.size() == 1);
    CHECK(undefined[0].message == "expected valid YAML, got an alias to an undefined anchor");
}

TEST_CASE("an alias bomb stops at the error cap without expanding anything", "[yaml_tree]") {
    // The "billion laughs": nine levels of nine aliases would be 9^9 nodes walked.
    std::string bomb = "a0: &a0 [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n";
    for (int level = 1; level <= 9; ++level) {
        bomb += fmt::format("a{0}: &a{0} [", level);
        for (int k = 0; k < 9; ++k) bomb += fmt::format("{}*a{}", k ? ", " : "", level - 1);
        bomb += "]\n";
    }
    const auto errors = errors_of(bomb);
    REQUIRE(errors.size() == 21);  // the cap of 20, then the note that more were dropped
    CHECK(errors[0].message == "expected plain values (no anchors or aliases), got anchor '&a0'");
    CHECK(errors[0].position == Position{1, 5});
    CHECK(errors[1].message == "expected plain values (no anchors or aliases), got anchor '&a1'");
    CHECK(errors[2].message == "expected plain values (no anchors or aliases), got alias '*a0'");
    CHECK_FALSE(errors[20].position.known());
    CHECK(errors[20].message ==
          "expected at most 20 errors per file, got more (the rest are not reported)");
}

TEST_CASE("nesting is limited, by our guard and by yaml-cpp's", "[yaml_tree]") {
    // Closed brackets: the mapping is level 1, so the 64th '[' (column 4 + 63) opens
    // level 65.
    const std::string closed = "a: " + std::string(70, '[') + "1" + std::string(70, ']');
    auto errors = errors_of(closed);
    REQUIRE(errors.size() == 1);
    CHECK(errors[0].position == Position{1, 67});
    CHECK(errors[0].message ==
          "expected at most 64 levels of nesting, got nesting deeper than 64 levels");
    // Unclosed brackets: yaml-cpp reads each '[' after the first as a list holding a
    // compact mapping, two levels a bracket, so level 65 is the mapping at column 4 + 32.
    const std::string deep = "a: " + std::string(100000, '[');
    errors = errors_of(deep);
    REQUIRE(errors.size() == 1);
    CHECK(errors[0].position == Position{1, 36});
    CHECK(errors[0].message ==
          "expected at most 64 levels of nesting, got nesting deeper than 64 levels");
    YamlReadOptions lenient;
    lenient.max_depth = 1000000;
    errors = errors_of(deep, lenient);
    REQUIRE(errors.size() == 1);
    // yaml-cpp's DeepRecursion ("bad file") said as what it is.
    CHECK(errors[0].message.find("bad file") == std::string::npos);
    CHECK(errors[0].message.rfind("expected at most ", 0) == 0);
    CHECK(errors[0].message.find("levels of nesting, got nesting deeper than") !=
          std::string::npos);
    CHECK(errors[0].position.line == 1);
    // 63 levels inside the mapping are fine.
    const std::string ok = "a: " + std::string(63, '[') + "1" + std::string(63, ']') + "\n";
    CHECK(errors_of(ok).empty());
}

TEST_CASE("syntax errors carry yaml-cpp's position, said as what was found", "[yaml_tree]") {
    auto errors = errors_of("a: [1, 2\n");
    REQUIRE(errors.size() == 1);
    CHECK(errors[0].message == "expected valid YAML, got a [ list that is not closed with ']'");
    CHECK(errors[0].position.line >= 1);
    errors = errors_of("a: \"x\\qy\"\n");
    REQUIRE(errors.size() == 1);
    CHECK(errors[0].message ==
          "expected valid YAML, got a syntax error (unknown escape character: q)");
    CHECK(errors[0].position == Position{1, 8});  // yaml-cpp's mark: just after the escape
}

TEST_CASE("a quoted string left open is refused, with or without a final line break",
          "[yaml_tree]") {
    // yaml-cpp 0.7.0 itself accepts the first, taking the rest of the file as the string.
    const std::string message =
        "expected valid YAML, got a quoted string that is not closed (it runs to the end of "
        "the file)";
    for (const char* text : {"a: 1\nb: \"open\nc: 2\n", "a: 1\nb: 'open\nc: 2\n"}) {
        const auto errors = errors_of(text);
        REQUIRE(errors.size() == 1);
        CHECK(errors[0].position == Position{2, 4});
        CHECK(errors[0].message == message);
    }
    const auto at_eof = errors_of("a: 1\nb: \"open");
    REQUIRE(at_eof.size() == 1);
    CHECK(at_eof[0].position == Position{2, 9});  // yaml-cpp's mark: the end of the file
    CHECK(at_eof[0].message == message);
    // Escaped and doubled quotes do not close a string; block scalars have no quotes.
    const YamlNode root = parse_yaml("a: \"x\\\"y\"\nb: 'it''s'\nc: |\n  \"\n", "t.yaml");
    CHECK(root.find("a")->text == "x\"y");
    CHECK(root.find("b")->text == "it's");
    CHECK(root.find("c")->text == "\"\n");
    CHECK_FALSE(detail::quote_is_closed("'it''", 0));
    CHECK_FALSE(detail::quote_is_closed("\"a\\\"", 0));
    CHECK(detail::quote_is_closed("\"a\\\\\"", 0));
}

TEST_CASE("empty, blank and comment-only texts say so", "[yaml_tree]") {
    YamlReadOptions options;
    options.expected_root = "a mapping with 'kind'";
    for (const char* text : {"", "\n\n  \n", "\xEF\xBB\xBF"}) {
        const auto errors = errors_of(text, options);
        REQUIRE(errors.size() == 1);
        CHECK(errors[0].message == "expected a mapping with 'kind', got an empty file");
        CHECK_FALSE(errors[0].position.known());
        CHECK(errors[0].to_string() ==
              "t.yaml: error: expected a mapping with 'kind', got an empty file");
    }
    const auto comments = errors_of("# nothing\n   # here\n", options);
    REQUIRE(comments.size() == 1);
    CHECK(comments[0].message ==
          "expected a mapping with 'kind', got only comments (no YAML document)");
    // An explicit empty document is a document: its root is null.
    CHECK(parse_yaml("---\n", "t.yaml").is_null());
}

TEST_CASE("binary data and invalid UTF-8 are refused at the first bad byte", "[yaml_tree]") {
    struct Bad {
        std::string text;
        Position at;
        std::string what;
    };
    const Bad cases[] = {
        {std::string("a: 1\nb: x\0y\n", 11), {2, 5}, "byte 0x00"},
        {"a: \x07\n", {1, 4}, "byte 0x07"},
        {"a: \x7f\n", {1, 4}, "byte 0x7f"},
        {"a: \xff\n", {1, 4}, "invalid UTF-8 byte 0xff"},
        {"a: \xc0\xaf\n", {1, 4}, "invalid UTF-8 byte 0xc0"},          // overlong '/'
        {"a: \xe0\x80\xaf\n", {1, 4}, "invalid UTF-8 byte 0xe0"},      // overlong
        {"a: \xed\xa0\x80\n", {1, 4}, "invalid UTF-8 byte 0xed"},      // surrogate U+D800
        {"a: \xf4\x90\x80\x80\n", {1, 4}, "invalid UTF-8 byte 0xf4"},  // above U+10FFFF
        {"a: \xce\n", {1, 4}, "invalid UTF-8 byte 0xce"},              // truncated
        {"é: \xce", {1, 4}, "invalid UTF-8 byte 0xce"},                // truncated at the end
    };
    for (const auto& c : cases) {
        const auto errors = errors_of(c.text);
        REQUIRE(errors.size() == 1);
        CHECK(errors[0].position == c.at);
        CHECK(errors[0].message == "expected YAML text (UTF-8), got binary data (" + c.what + ")");
    }
    // Every well-formed sequence passes: 1 to 4 bytes, the largest code point, tabs, CRLF.
    CHECK_FALSE(detail::find_binary(
        "a: \x24 \xc2\xa2 \xe2\x82\xac \xf0\x90\x8d\x88 \xf4\x8f\xbf\xbf\t\r\n"));
}

TEST_CASE("tabs in indentation are reported on every line", "[yaml_tree]") {
    const auto errors = errors_of("a:\n\tb: 1\n  \tc: 2\nd: \"x\ty\"  # tab\tinside\n");
    REQUIRE(errors.size() == 2);
    CHECK(errors[0].position == Position{2, 1});
    CHECK(errors[1].position == Position{3, 3});
    CHECK(errors[0].message == "expected spaces for indentation, got a tab");
}

TEST_CASE("a second document is refused", "[yaml_tree]") {
    const auto errors = errors_of("a: 1\n---\nb: 2\n");
    REQUIRE(errors.size() == 1);
    CHECK(errors[0].position == Position{2, 1});
    CHECK(errors[0].message == "expected one YAML document, got a second one");
}

TEST_CASE("keys must be names", "[yaml_tree]") {
    const auto errors = errors_of("? [1, 2]\n: x\n");
    REQUIRE(errors.size() == 1);
    CHECK(errors[0].message == "expected a key (a name), got a list of 2 items");
}

TEST_CASE("the text size limit is checked before parsing", "[yaml_tree]") {
    YamlReadOptions small;
    small.max_bytes = 8;
    CHECK(errors_of("a: 12345", small).empty());  // exactly 8 bytes
    const auto errors = errors_of("a: 123456", small);
    REQUIRE(errors.size() == 1);
    CHECK(errors[0].message ==
          "expected a file of at most 8 bytes (experiment files are at most 1 MiB), got 9 bytes");
}

TEST_CASE("files: missing, directories, the 1 MiB limit", "[yaml_tree]") {
    const TempDir dir;
    auto errors = file_errors_of(dir.path() / "absent.yaml");
    REQUIRE(errors.size() == 1);
    CHECK(errors[0].message == "expected a YAML file, got no such file or directory");
    CHECK(errors[0].file == (dir.path() / "absent.yaml").string());

    errors = file_errors_of(dir.path());
    REQUIRE(errors.size() == 1);
    CHECK(errors[0].message == "expected a YAML file, got a directory");

    // Exactly 1 MiB of valid YAML loads; one byte more does not.
    const std::size_t mib = std::size_t{1} << 20;
    std::string text = "a: 1\n#";
    text += std::string(mib - text.size() - 1, 'x') + "\n";
    REQUIRE(text.size() == mib);
    CHECK(read_yaml_file(dir.write("mib.yaml", text)).find("a")->text == "1");
    errors = file_errors_of(dir.write("over.yaml", text + " "));
    REQUIRE(errors.size() == 1);
    CHECK(errors[0].message ==
          "expected a file of at most 1048576 bytes (experiment files are at "
          "most 1 MiB), got 1048577 bytes");
}

TEST_CASE("scalars under the YAML 1.2 core schema", "[yaml_tree]") {
    struct Number {
        const char* text;
        double value;
    };
    const Number numbers[] = {{"0", 0},      {"-1", -1}, {"+2", 2},      {"1.5", 1.5},
                              {".5", 0.5},   {"5.", 5},  {"1e-9", 1e-9}, {"-2.5E+3", -2500},
                              {"1e-400", 0}, {"007", 7}};
    for (const auto& n : numbers) {
        const auto v = number_value(scalar(n.text));
        REQUIRE(v);
        CHECK(*v == n.value);
        CHECK(scalar_kind(scalar(n.text)) == ScalarKind::number);
    }
    CHECK(std::isnan(*number_value(scalar(".nan"))));
    CHECK(*number_value(scalar("-.inf")) == -HUGE_VAL);
    CHECK(*number_value(scalar("+.Inf")) == HUGE_VAL);
    CHECK(*number_value(scalar("1e999")) == HUGE_VAL);
    CHECK(*number_value(scalar("-1e999")) == -HUGE_VAL);
    for (const char* text : {"", "-", ".", "e5", "1e", "1e+", "0x10", "1_000", "1.2.3", "nan",
                             "inf", "one", "1 2", "--1"})
        CHECK_FALSE(number_value(scalar(text)));
    CHECK_FALSE(number_value(scalar("1.5", false)));  // quoted: a string
    CHECK(scalar_kind(scalar("true")) == ScalarKind::boolean);
    CHECK(scalar_kind(scalar("FALSE")) == ScalarKind::boolean);
    CHECK(scalar_kind(scalar("yes")) == ScalarKind::text);  // YAML 1.1 only
    CHECK(scalar_kind(scalar("~")) == ScalarKind::null);
    CHECK(scalar_kind(scalar("null")) == ScalarKind::null);
    CHECK(scalar_kind(scalar("null", false)) == ScalarKind::text);
}

TEST_CASE("describe says what a node is", "[yaml_tree]") {
    const YamlNode root = parse_yaml(
        "a: 0.5\nb: \"0.5\"\nc: high\nd: true\ne:\nf: []\ng: [1]\nh: [1, 2]\ni: {x: 1}\nj: .nan\n",
        "t.yaml");
    CHECK(describe(*root.find("a")) == "0.5");
    CHECK(describe(*root.find("b")) == "the string \"0.5\" (a number in quotes)");
    CHECK(describe(*root.find("c")) == "the string 'high'");
    CHECK(describe(*root.find("d")) == "the boolean true");
    CHECK(describe(*root.find("e")) == "nothing");
    CHECK(describe(*root.find("f")) == "an empty list");
    CHECK(describe(*root.find("g")) == "a list of 1 item");
    CHECK(describe(*root.find("h")) == "a list of 2 items");
    CHECK(describe(*root.find("i")) == "a mapping");
    CHECK(describe(*root.find("j")) == ".nan");
    CHECK(describe(scalar(std::string(60, 'x'))) == "the string '" + std::string(40, 'x') + "...'");
}
