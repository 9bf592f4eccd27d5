// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The subcommands of quartic-report. Each add_* registers its flags on the app and
// returns the function that runs it once the command line is parsed; main() maps what
// it throws to an exit status (docs/design.md §3: api::UsageError, api::InputProblems and
// core::DomainError -> 2, api::ComparisonsFailed -> 3, anything else -> 1).
#include <functional>

#include "cli/completion.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace quartic::cli {

struct Subcommand {
    CLI::App* app = nullptr;
    std::function<void()> run;
};

Subcommand add_params(CLI::App& app);      // params.cpp
Subcommand add_solve(CLI::App& app);       // solve.cpp
Subcommand add_spacecraft(CLI::App& app);  // spacecraft.cpp
Subcommand add_attitude(CLI::App& app);    // attitude.cpp
Subcommand add_pendulum(CLI::App& app);    // pendulum.cpp
Subcommand add_run(CLI::App& app);         // experiments.cpp
Subcommand add_check(CLI::App& app);       // experiments.cpp
Subcommand add_new(CLI::App& app);         // experiments.cpp
Subcommand add_recipe(CLI::App& app);      // experiments.cpp

// The word lists of the completions (cli/completion.hpp): KIND, the kinds of `new`.
WordLists completion_words();  // experiments.cpp

}  // namespace quartic::cli
