// SPDX-License-Identifier: BSD-3-Clause
// The registry against the documents that describe it: every kind's key table against
// templates/SCHEMA.md, every starter against the key table's defaults, and the lists of
// kinds against the starter files.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "report/experiment.hpp"
#include "report/pipeline.hpp"
#include "report/yaml_tree.hpp"

using namespace quartic::report;
namespace fs = std::filesystem;

namespace {

const fs::path templates_dir = QUARTIC_TEMPLATES;

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The first Markdown table after the heading line `heading` in SCHEMA.md.
std::string table_after(const std::string& doc, const std::string& heading) {
    const auto h = doc.find("\n" + heading + "\n");
    if (h == std::string::npos) return "(no heading '" + heading + "')";
    auto start = doc.find("\n| key |", h);
    if (start == std::string::npos) return "(no table under '" + heading + "')";
    ++start;
    auto end = start;
    while (end < doc.size() && doc[end] == '|') end = doc.find('\n', end) + 1;
    return doc.substr(start, end - start);
}

// On a mismatch, the generated section is written beside the test binary to paste in.
void check_table(const std::string& doc, const std::string& heading, const std::string& expected) {
    INFO(heading);
    const std::string got = table_after(doc, heading);
    if (got != expected) {
        std::ofstream("schema-expected.md", std::ios::app) << heading << "\n\n" << expected << "\n";
        WARN("the generated table is in schema-expected.md of the working directory");
    }
    CHECK(got == expected);
}

std::string size_text(FigureSize s) { return fmt::format("`[{}, {}]`", s[0], s[1]); }

}  // namespace

TEST_CASE("every list of kinds is the registry's", "[registry]") {
    const auto& names = kind_names();
    REQUIRE(names.size() == std::variant_size_v<ExperimentSpec>);
    CHECK(std::set<std::string>(names.begin(), names.end()).size() == names.size());
    std::set<std::string> files;
    for (const auto& f : fs::directory_iterator(templates_dir)) {
        const std::string stem = f.path().stem().string();
        if (stem.rfind("starter-", 0) == 0) files.insert(stem.substr(8));
    }
    CHECK(files == std::set<std::string>(names.begin(), names.end()));
    for (const auto& name : names) {
        INFO(name);
        const auto spec = default_spec(name);
        REQUIRE(spec);
        CHECK(kind_name(*spec) == name);
        REQUIRE(starter_text(name));
        CHECK(*starter_text(name) == slurp(templates_dir / ("starter-" + name + ".yaml")));
    }
    CHECK_FALSE(default_spec("wik"));
    CHECK_FALSE(starter_text("wik"));
}

TEST_CASE("SCHEMA.md's key tables are the registry's", "[registry]") {
    const std::string doc = slurp(templates_dir / "SCHEMA.md");
    check_table(doc, "## Keys of every kind", schema_table(schema_rows(FigureSettings::keys())));
    std::vector<std::string> sizes;
    for (const auto& name : kind_names()) {
        const ExperimentSpec spec = *default_spec(name);
        check_table(doc, "## kind: " + name, schema_table(kind_schema_rows(spec)));
        sizes.push_back(name + " " + size_text(default_size(spec)));
    }
    const std::string size_line = fmt::format("{}.", fmt::join(sizes, ", "));
    INFO(size_line);
    CHECK(doc.find(size_line) != std::string::npos);
}

TEST_CASE("a schema table changed by hand no longer matches", "[registry]") {
    // The check above compares text: one default edited is a difference.
    const std::string table = schema_table(kind_schema_rows(WickSpec{}));
    std::string edited = table;
    const auto at = edited.find("| 400 |");
    REQUIRE(at != std::string::npos);
    edited.replace(at, 7, "| 401 |");
    CHECK(edited != table);
    CHECK(table.find("| `energy` | number | 1 | above 0, at most 1e6: ") != std::string::npos);
}

TEST_CASE("every starter loads as its kind and shows each key at its default", "[registry]") {
    for (const auto& name : kind_names()) {
        INFO(name);
        const fs::path file = templates_dir / ("starter-" + name + ".yaml");
        const Experiment e = load_experiment(file);
        REQUIRE(e.kind() == name);
        const FigureSize size = default_size(e.spec);
        CHECK(e.figure.width_in == size[0]);
        CHECK(e.figure.height_in == size[1]);
        const YamlNode root = read_yaml_file(file, {std::uintmax_t{1} << 20, 64, 20, "a mapping"});
        // Every key with a default is in the starter and holds the default; optional keys
        // (absent unless given) and the kind's own lists may be left out.
        std::visit(
            [&](const auto& spec) {
                using Spec = std::decay_t<decltype(spec)>;
                const Spec defaults{};
                for (const auto& k : Spec::keys()) {
                    INFO(k.name);
                    std::visit(
                        [&](auto member) {
                            using M = decltype(member);
                            if constexpr (std::is_same_v<M, std::monostate>) {
                            } else if constexpr (std::is_same_v<M, std::optional<double> Spec::*>) {
                                CHECK(spec.*member == defaults.*member);
                            } else {
                                CHECK(root.find(k.name) != nullptr);
                                CHECK(spec.*member == defaults.*member);
                            }
                        },
                        k.member);
                }
            },
            e.spec);
    }
}

TEST_CASE("every kind's figure takes the experiment's size, dpi and style", "[registry]") {
    const quartic::plot::Style paper;
    const std::string paper_family = paper.font.family;
    for (const auto& name : kind_names()) {
        INFO(name);
        Experiment e = load_experiment(templates_dir / ("starter-" + name + ".yaml"));
        e.figure.width_in = 7.25;
        e.figure.height_in = 3.5;
        e.figure.dpi = 72;
        const Rendered r = build_experiment(e);
        CHECK(r.built.figure.width_in == 7.25);
        CHECK(r.built.figure.height_in == 3.5);
        CHECK(r.built.figure.dpi == 72);
        CHECK(r.built.figure.style.font.family == paper_family);
    }
}

TEST_CASE("the kinds that animate are those that declare the capability", "[registry]") {
    CHECK(animated_kind_names() == std::vector<std::string>{"attitude", "inertia_modulation"});
    for (const std::string& name : kind_names()) {
        INFO(name);
        Experiment e;
        e.spec = *default_spec(name);
        const bool animates = std::find(animated_kind_names().begin(), animated_kind_names().end(),
                                        name) != animated_kind_names().end();
        set_animation(e, {AnimationFormat::gif});
        CHECK(animation_info(e).has_value() == animates);
    }
}
