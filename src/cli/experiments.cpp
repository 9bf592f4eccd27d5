// SPDX-License-Identifier: BSD-3-Clause
// quartic-report run | check | new | recipe: YAML experiments in, figures and reports out
// (api::run, api::check; docs/design.md §3). This file registers the flags, prints the
// progress and diagnostics the command layer reports, and draws the progress bar.
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "api/commands.hpp"
#include "cli/commands.hpp"
#include "cli/flags.hpp"
#include "cli/output.hpp"
#include "cli/progress.hpp"
#include "cli/text.hpp"
#include "report/kinds/registry.hpp"
#include "report/recipe.hpp"

namespace quartic::cli {
namespace {

struct RunFlags {
    RunFlags() { args.interrupt_cleanup = true; }
    api::RunArgs args;
    ValueFlags flags;
    bool quiet = false;
};

std::filesystem::path read_path(std::string_view, std::string_view text) {
    return std::filesystem::path(text);
}

// The command's side of a run or check: progress lines unless --quiet, every failed
// comparison, and the progress bar on a terminal.
class Printer : public api::Events {
public:
    Printer(std::string command, bool quiet) : command_(std::move(command)), quiet_(quiet) {}
    void started(long figures, long frames) override {
        bar_.emplace(command_, figures, frames, !quiet_ && stderr_is_terminal());
    }
    void figure_done() noexcept override { bar_->figure_done(); }
    void frame_done() noexcept override { bar_->frame_done(); }
    void finished() noexcept override { bar_.reset(); }
    void progress(std::string_view line) override {
        if (!quiet_) print_line(line);
    }
    void failure(std::string_view line) override { print_line(line); }
    void warning(std::string_view line) override { print_line(line); }

private:
    std::string command_;
    bool quiet_;
    std::optional<ProgressBar> bar_;
};

// "FILE: ok (KIND)" for a good file, its diagnostics for a bad one, in the order given;
// the layout's faults on stderr (with --strict they fail the check, exit 2).
void check_experiments(const std::vector<std::string>& files, bool quiet, bool strict) {
    Printer printer("check", quiet);
    bool bad = false;
    for (const api::Checked& c : api::check(files, printer)) {
        if (c.problems.empty()) {
            bad = bad || (strict && !c.warnings.empty());
            if (!quiet) say("{}: ok ({})", c.file, c.kind);  // valid; its layout faults above
            continue;
        }
        bad = true;
        print_lines(c.problems);
    }
    if (bad) throw api::InputProblems("");
}

}  // namespace

Subcommand add_run(CLI::App& app) {
    auto flags = std::make_shared<RunFlags>();
    CLI::App* sub =
        app.add_subcommand("run", "Render experiment files to NAME.png, NAME.pdf and NAME.json");
    sub->add_option("files", flags->args.files, "experiment files (YAML; - reads standard input)")
        ->required()
        ->type_name("FILE.yaml...");
    ValueFlags& v = flags->flags;
    api::RunArgs& a = flags->args;
    v.add(*sub, a.output, "-o,--output", "DIR", "write into DIR (default: the current directory)",
          read_path);
    v.add(*sub, a.format, "--format", "png,pdf,svg,gif,mp4",
          "the files to write, replacing the default: png,pdf and the animations "
          "each experiment asks for (gif, mp4: kinds attitude, inertia_modulation)",
          read_items);
    v.add(*sub, a.jobs, "--jobs", "N", "render N files at once (default: the number of cores)",
          [](std::string_view flag, std::string_view text) { return read_integer(flag, text); });
    v.add(*sub, a.paper, "--paper", "FILE.pdf",
          "also assemble every figure into one report: a validation table, then a page per figure",
          read_path);
    v.add(*sub, a.html, "--html", "FILE.html",
          "also write one HTML page of the run: the validation table, then every "
          "figure with its files (links relative to the page; each experiment copied "
          "beside its figure as NAME.yaml)",
          read_path);
    sub->add_flag("--quiet", flags->quiet,
                  "no progress lines, no progress bar (drawn only when stderr is a terminal)");
    sub->add_flag("--no-fail", flags->args.no_fail,
                  "exit 0 when a comparison fails its tolerance (still named on stderr)");
    sub->footer(
        "Every file is checked before anything is written; bad input writes nothing (exit 2). "
        "No input, special file or other output of the run is overwritten (exit 2). A "
        "comparison beyond its tolerance is named on stderr and gives exit 3 once every file "
        "is written. SIGINT/SIGTERM remove the temporaries (exit 130/143).");
    return {sub, [flags] {
                flags->flags.read();
                Printer printer("run", flags->quiet);
                (void)api::run(flags->args, printer);
            }};
}

Subcommand add_check(CLI::App& app) {
    auto files = std::make_shared<std::vector<std::string>>();
    auto quiet = std::make_shared<bool>(false);
    CLI::App* sub =
        app.add_subcommand("check", "Validate experiment files without writing anything");
    sub->add_option("files", *files, "experiment files (YAML; - reads standard input)")
        ->required()
        ->type_name("FILE.yaml...");
    auto strict = std::make_shared<bool>(false);
    sub->add_flag("--quiet", *quiet, "print nothing for good files");
    sub->add_flag("--strict", *strict,
                  "a fault of a figure's layout (text on text or on the data, off the figure, "
                  "a sparse panel) fails the check (exit 2)");
    return {sub, [files, quiet, strict] { check_experiments(*files, *quiet, *strict); }};
}

Subcommand add_new(CLI::App& app) {
    auto kind = std::make_shared<std::string>();
    CLI::App* sub = app.add_subcommand("new", "Print a commented starter experiment of one kind");
    // Not required by CLI11, so that a missing kind is answered with the list of kinds.
    sub->add_option("kind", *kind, "the figure kind")->type_name("KIND");
    const std::string kinds = fmt::format("{}", fmt::join(report::kind_names(), ", "));
    sub->footer("Kinds: " + kinds + ".");
    return {sub, [kind, kinds] {
                const auto text = report::starter_text(*kind);
                if (!text)
                    throw api::UsageError(fmt::format(
                        "KIND: expected one of {}, got {}", kinds,
                        kind->empty() ? std::string("nothing") : fmt::format("'{}'", *kind)));
                write_stdout(*text);
            }};
}

Subcommand add_recipe(CLI::App& app) {
    auto file = std::make_shared<std::string>();
    CLI::App* sub = app.add_subcommand(
        "recipe", "Print the experiment that made a figure, from its NAME.png or NAME.json");
    sub->add_option("file", *file, "a PNG or JSON file written by run")
        ->required()
        ->type_name("FIGURE.png|FIGURE.json");
    sub->footer(
        "quartic-report recipe f.png > f.yaml && quartic-report run f.yaml gives the "
        "figure again, byte for byte.");
    return {sub, [file] {
                std::string text;
                try {
                    text = report::recipe_of(*file);
                } catch (const std::invalid_argument& e) {
                    throw api::UsageError(fmt::format("{}: {}", *file, e.what()));
                }
                write_stdout(text);
            }};
}

WordLists completion_words() { return {{"KIND", report::kind_names()}}; }

}  // namespace quartic::cli
