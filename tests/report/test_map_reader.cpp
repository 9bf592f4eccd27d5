// SPDX-License-Identifier: BSD-3-Clause
#include <catch2/catch.hpp>

#include "report/map_reader.hpp"
#include "support.hpp"

using namespace quartic::report;

namespace {

std::vector<std::string> messages(const Diagnostics& d) {
    std::vector<std::string> out;
    for (const auto& x : d.list()) out.push_back(x.message);
    return out;
}

}  // namespace

TEST_CASE("bounds contain and describe their interval", "[schema]") {
    const Bounds closed = Bounds::closed(30, 600);
    CHECK(closed.contains(30));
    CHECK(closed.contains(600));
    CHECK_FALSE(closed.contains(29.999));
    CHECK(closed.describe(true) == "an integer from 30 to 600");
    const Bounds half = Bounds::above_up_to(0, 1);
    CHECK_FALSE(half.contains(0));
    CHECK(half.contains(1));
    CHECK(half.describe(false) == "a number above 0 and at most 1");
    CHECK(Bounds::above(0).describe(false) == "a positive number");
    CHECK(Bounds::above(2).describe(false) == "a number above 2");
    CHECK(Bounds::any().describe(false) == "a finite number");
    CHECK(Bounds::closed(1e-6, 0.1).describe(false) == "a number from 1e-06 to 0.1");
}

TEST_CASE("edit distance counts insertions, deletions, substitutions, swaps", "[schema]") {
    CHECK(edit_distance("", "") == 0);
    CHECK(edit_distance("abc", "") == 3);
    CHECK(edit_distance("kitten", "sitting") == 3);  // k->s, e->i, +g
    CHECK(edit_distance("caes", "cases") == 1);
    CHECK(edit_distance("smaples", "samples") == 1);  // one swap of neighbours
    CHECK(edit_distance("ca", "abc") == 3);           // optimal string alignment, not Damerau
    CHECK(edit_distance("flaw", "lawn") == 2);
}

TEST_CASE("did-you-mean picks a close name or none", "[schema]") {
    const std::vector<std::string> keys{"kind", "title", "samples", "markers", "tolerance"};
    CHECK(closest_name("smaples", keys) == "samples");
    CHECK(closest_name("tolerence", keys) == "tolerance");
    CHECK(closest_name("TITLE", keys) == "title");
    CHECK(closest_name("knd", keys) == "kind");
    CHECK_FALSE(closest_name("colour", keys));
    CHECK_FALSE(closest_name("x", keys));
}

TEST_CASE("a map reader takes defaults, checks types and ranges", "[schema]") {
    const YamlNode root = parse_yaml(
        "dpi: 300\nsamples: 12.5\ntitle: 42\nsize: [4, 3]\n"
        "lo: -0.5\nname: [a]\nempty:\n",
        "s.yaml");
    Diagnostics diag("s.yaml");
    MapReader r(root, diag);
    CHECK(r.integer("dpi", 150, Bounds::closed(30, 600)) == 300);
    CHECK(r.integer("markers", 33, Bounds::closed(0, 100)) == 33);     // absent: the default
    CHECK(r.integer("samples", 400, Bounds::closed(2, 1000)) == 400);  // wrong: the default
    CHECK(r.text("title", "") == "42");  // a plain number is text where text is asked
    CHECK(r.pair("size", {10, 6}, {"width_in", "height_in"}, Bounds::closed(1, 40), false) ==
          std::array<double, 2>{4, 3});
    CHECK(r.number("lo", 0, Bounds::above(0)) == 0);
    CHECK(r.text("name", "x") == "x");
    CHECK_FALSE(r.optional_number("empty", Bounds::any()));
    CHECK_FALSE(r.required_number("needed", Bounds::any()));
    CHECK(r.reject_unknown("a test"));
    const std::vector<std::string> want{
        "expected 'samples' to be an integer from 2 to 1000, got 12.5",
        "expected 'lo' to be a positive number, got -0.5",
        "expected 'name' to be text, got a list of 1 item",
        "expected 'empty' to be a finite number, got nothing",
        "expected key 'needed' (a finite number), got a mapping without it",
    };
    CHECK(messages(diag) == want);
    // A missing value points at its key.
    CHECK(diag.list()[3].position == Position{7, 1});
    CHECK(diag.list()[4].position == Position{1, 1});
}

TEST_CASE("signs are -1, 0 or 1", "[schema]") {
    const YamlNode root = parse_yaml("a: -1\nb: 0\nc: 1\nd: 2\ne: 0.5\nf: -0\ng: one\n", "s.yaml");
    Diagnostics diag("s.yaml");
    MapReader r(root, diag, "case 7");
    CHECK(r.required_sign("a") == -1);
    CHECK(r.required_sign("b") == 0);
    CHECK(r.required_sign("c") == 1);
    CHECK_FALSE(r.required_sign("d"));
    CHECK_FALSE(r.required_sign("e"));
    CHECK(r.required_sign("f") == 0);
    CHECK_FALSE(r.required_sign("g"));
    const std::vector<std::string> want{
        "expected 'd' of case 7 to be -1, 0 or 1, got 2",
        "expected 'e' of case 7 to be -1, 0 or 1, got 0.5",
        "expected 'g' of case 7 to be -1, 0 or 1, got the string 'one'",
    };
    CHECK(messages(diag) == want);
}

TEST_CASE("fixed-length lists check length, each item and order", "[schema]") {
    const YamlNode root =
        parse_yaml("a: [1, 2, 3]\nb: [2, 1]\nc: [1, .inf]\nd: 5\ne: [1, 1]\n", "s.yaml");
    Diagnostics diag("s.yaml");
    MapReader r(root, diag);
    const std::array<std::string, 2> names{"min", "max"};
    for (const char* key : {"a", "b", "c", "d", "e"})
        CHECK(r.pair(key, {0, 1}, names, Bounds::any(), true) == std::array<double, 2>{0, 1});
    const std::vector<std::string> want{
        "expected 'a' to be a list of 2 numbers [min, max], got a list of 3 items",
        "expected 'b' to be increasing [min < max], got [2, 1]",
        "expected the max in 'c' to be a finite number, got .inf",
        "expected 'd' to be a list of 2 numbers [min, max], got 5",
        "expected 'e' to be increasing [min < max], got [1, 1]",
    };
    CHECK(messages(diag) == want);
    CHECK(diag.list()[2].position == Position{3, 8});
}

TEST_CASE("unknown keys are reported with a suggestion or the known keys", "[schema]") {
    const YamlNode root = parse_yaml("kind: x\nsmaples: 3\ncolour: red\n", "s.yaml");
    Diagnostics diag("s.yaml");
    MapReader r(root, diag);
    r.allow("kind");
    r.allow("samples");
    CHECK_FALSE(r.reject_unknown("a test file"));
    const std::vector<std::string> want{
        "expected a key of a test file, got unknown key 'smaples' (did you mean 'samples'?)",
        "expected a key of a test file, got unknown key 'colour' (known keys: kind, samples)",
    };
    CHECK(messages(diag) == want);
    CHECK(diag.list()[0].position == Position{2, 1});
    CHECK(diag.list()[1].position == Position{3, 1});
}

TEST_CASE("diagnostics sort by position and stop at the cap", "[schema]") {
    Diagnostics diag("f.yaml", 3);
    diag.error({5, 1}, "e");
    diag.error({2, 9}, "b");
    diag.error({2, 3}, "a");
    diag.error({1, 1}, "dropped");
    diag.error({1, 1}, "dropped too");
    CHECK(diag.full());
    diag.sort_by_position();
    REQUIRE(diag.list().size() == 4);
    CHECK(diag.list()[0].message == "a");
    CHECK(diag.list()[1].message == "b");
    CHECK(diag.list()[2].message == "e");
    CHECK(diag.list()[3].to_string() ==
          "f.yaml: error: expected at most 3 errors per file, got more (the rest are not "
          "reported)");
    try {
        diag.throw_if_any();
        FAIL("no InputError");
    } catch (const InputError& e) {
        CHECK(std::string(e.what()).rfind("f.yaml:2:3: error: a\nf.yaml:2:9: error: b\n", 0) == 0);
    }
}
