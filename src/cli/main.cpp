// SPDX-License-Identifier: BSD-3-Clause
// quartic-report: the command line (docs/design.md §3). Exit status 0 on success, 2 for bad
// input (a malformed flag or value, or values outside the physics), 1 for an internal
// or I/O failure; diagnostics go to stderr as one line, data to stdout.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "api/arguments.hpp"
#include "api/commands.hpp"
#include "api/environment.hpp"
#include "cli/commands.hpp"
#include "cli/completion.hpp"
#include "cli/flags.hpp"
#include "cli/output.hpp"
#include "core/error.hpp"
#include "report/provenance.hpp"

namespace {

namespace api = quartic::api;
namespace cli = quartic::cli;

constexpr int exit_bad_input = 2;
constexpr int exit_failure = 1;
constexpr int exit_comparison_failed = 3;

// CLI11 takes the argument after a value flag as its value whatever it looks like, so
// "--sigma --gamma 0" would set σ to "--gamma" and then complain about a stray "0".
// No value of ours starts with "--": report the missing value against its flag.
void check_values_present(const std::vector<std::string>& args,
                          const std::vector<std::string>& value_flags) {
    for (std::size_t i = 0; i + 1 < args.size(); ++i) {
        const bool takes_value =
            std::find(value_flags.begin(), value_flags.end(), args[i]) != value_flags.end();
        if (takes_value && args[i + 1].starts_with("--"))
            throw api::UsageError(
                fmt::format("{}: expected a value, got the flag '{}'", args[i], args[i + 1]));
    }
}

// The message on one line: newlines of multi-line CLI11 texts become spaces.
std::string one_line(std::string_view text) {
    std::string line(text);
    std::replace(line.begin(), line.end(), '\n', ' ');
    while (!line.empty() && line.back() == ' ') line.pop_back();
    return line;
}

int fail(std::string_view where, std::string_view message, int status) {
    cli::say("{}: {}", where, one_line(message));
    return status;
}

// "params, solve, ... or recipe": every subcommand of app, in the order of --help.
std::string subcommand_names(const CLI::App& app) {
    std::vector<std::string> names;
    for (const CLI::App* sub : cli::subcommands(app)) names.push_back(sub->get_name());
    const std::string last = names.back();
    names.pop_back();
    return fmt::format("{} or {}", fmt::join(names, ", "), last);
}

// CLI11's parse errors: help and version go to stdout with status 0; every other one
// is bad input, reported on one line.
int parse_error(CLI::App& app, const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    if (app.get_subcommands().empty() && dynamic_cast<const CLI::RequiredError*>(&e)) {
        const auto stray = app.remaining();
        const std::string what =
            stray.empty() ? "a subcommand is required"
                          : fmt::format("'{}' is neither a subcommand nor a flag", stray.front());
        return fail(app.get_name(),
                    fmt::format("{}: expected {} (see --help)", what, subcommand_names(app)),
                    exit_bad_input);
    }
    return fail(app.get_name(), e.what(), exit_bad_input);
}

int run(const cli::Subcommand& sub, const std::string& where) {
    try {
        sub.run();
        return 0;
    } catch (const api::UsageError& e) {
        return fail(where, e.what(), exit_bad_input);
    } catch (const api::InputProblems& e) {
        cli::print_lines(e.what());
        return exit_bad_input;
    } catch (const api::ComparisonsFailed& e) {
        return fail(where, e.what(), exit_comparison_failed);
    } catch (const quartic::core::DomainError& e) {
        return fail(where, e.what(), exit_bad_input);
    } catch (const api::OutputError& e) {
        return fail(where, e.what(), exit_failure);
    } catch (const std::exception& e) {
        return fail(where, fmt::format("internal error: {}", e.what()), exit_failure);
    } catch (...) {
        return fail(where, "internal error", exit_failure);
    }
}

}  // namespace

int run_main(int argc, char** argv) {
    CLI::App app{
        "Spectral taxonomy of the quartic oscillator: parameters, solutions and "
        "spacecraft rotation.",
        "quartic-report"};
    app.set_version_flag("--version",
                         "quartic-report " + std::string(quartic::report::program_version()),
                         "print the version and exit");
    app.require_subcommand(1);
    app.footer(
        "Exit status: 0 success, 2 bad input, 1 internal or I/O failure (a failed write to "
        "stdout or stderr included), 3 run: every file written but a comparison failed its "
        "tolerance (--no-fail: 0).");

    const std::vector<cli::Subcommand> subs{
        cli::add_params(app),   cli::add_solve(app),    cli::add_spacecraft(app),
        cli::add_attitude(app), cli::add_pendulum(app), cli::add_run(app),
        cli::add_check(app),    cli::add_new(app),      cli::add_recipe(app)};
    std::vector<std::string> value_flags;
    for (const auto& sub : subs) {
        const auto names = cli::flag_names(*sub.app, cli::Flags::taking_values);
        value_flags.insert(value_flags.end(), names.begin(), names.end());
    }

    std::vector<std::string> args(argv + 1, argv + argc);
    // The completion scripts, from the definitions above (cli/completion.hpp); not in --help.
    if (!args.empty() && args[0] == "--completion") {
        try {
            cli::write_stdout(cli::completion_script(app, {args.begin() + 1, args.end()},
                                                     cli::completion_words()));
            return 0;
        } catch (const api::UsageError& e) {
            return fail(app.get_name(), e.what(), exit_bad_input);
        }
    }
    try {
        check_values_present(args, value_flags);
    } catch (const api::UsageError& e) {
        return fail(app.get_name(), e.what(), exit_bad_input);
    }
    std::reverse(args.begin(), args.end());  // CLI11 takes the arguments last first
    try {
        app.parse(args);
    } catch (const CLI::ParseError& e) {
        return parse_error(app, e);
    }
    for (const auto& sub : subs)
        if (sub.app->parsed()) return run(sub, app.get_name() + " " + sub.app->get_name());
    return fail(app.get_name(), "a subcommand is required (see --help)", exit_bad_input);
}

// A failed write to stdout or stderr (help text included) is an I/O failure: exit 1,
// unless the input was bad (2).
int main(int argc, char** argv) {
    quartic::api::sanitize_environment();  // before any thread starts (setenv)
    cli::guard_standard_streams();
    int status = exit_failure;
    try {
        status = run_main(argc, argv);
    } catch (...) {
        cli::print_line("quartic-report: internal error");
        status = exit_failure;
    }
    std::cout.flush();
    if (!std::cout) cli::note_output_failure();
    if (std::fflush(stdout) != 0) cli::note_output_failure();
    if (cli::output_failed() && status != exit_bad_input) status = exit_failure;
    return status;
}
