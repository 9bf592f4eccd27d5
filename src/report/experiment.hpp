// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Experiments: what one YAML file asks the report to draw, checked against the schema
// (templates/SCHEMA.md) and the physics before anything is computed.
//
//   const Experiment e = load_experiment("figures/validation-oscillatory.yaml");
//   if (const auto* v = std::get_if<ValidationSpec>(&e.spec)) ...
//
// load_experiment throws InputError carrying every diagnostic of the file. The kinds
// and their specs are those of report/kinds/registry.hpp.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>
#include <string_view>

#include "plot/layout_rule.hpp"
#include "report/kinds/registry.hpp"

namespace quartic::report {

// Keys every kind accepts.
struct FigureSettings {
    std::string title;    // empty: none
    std::string caption;  // empty: none
    std::string author;   // PDF metadata
    double width_in = 10;
    double height_in = 6;
    int dpi = 150;
    // A style sheet, resolved against the experiment file's directory.
    std::optional<std::filesystem::path> style;
    double tolerance = 1e-9;  // validation pass/fail threshold
    // The layout faults the author accepts (`layout_accept`, each given with its reason;
    // docs/design.md §3, "The layout check").
    std::vector<plot::LayoutAcceptance> layout_accept;

    // The key table of the keys every kind accepts (the first table of SCHEMA.md).
    static const KeyTable<FigureSettings>& keys();
};

struct Experiment {
    std::string name;                 // file name without extension: NAME.png
    std::filesystem::path file;       // as given
    std::filesystem::path directory;  // the file's directory
    FigureSettings figure;
    ExperimentSpec spec;
    std::string text;    // the file's bytes, as read (load_experiment; else empty)
    std::string sha256;  // of text, 64 hex digits

    std::string_view kind() const { return kind_name(spec); }
};

// Reads, validates and checks the physics of one experiment file; the file `-` is standard
// input (at most 1 MiB of it, as a file): its experiment is named `stdin` (stdin.png, ...),
// its diagnostics and provenance say `<stdin>`, and a style sheet is relative to the current
// directory.
inline constexpr std::string_view stdin_file = "-";
inline constexpr std::string_view stdin_name = "<stdin>";
Experiment load_experiment(const std::filesystem::path& file);
// Whether e was read from standard input (it has no file to link or compare).
bool from_stdin(const Experiment& e);

// The same from the file's text: `file` names it in diagnostics and anchors relative
// paths (the style sheet), and is not read.
Experiment parse_experiment(std::string_view text, const std::filesystem::path& file);

}  // namespace quartic::report
