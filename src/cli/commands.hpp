#pragma once
// The subcommands of quartic-report. Each add_* registers its flags on the app and
// returns the function that runs it once the command line is parsed; main() maps what
// it throws to an exit status (docs/design.md §3: UsageError and core::DomainError -> 2,
// ComparisonsFailed -> 3, anything else -> 1).
#include <functional>
#include <stdexcept>

namespace CLI {
class App;
}  // namespace CLI

namespace quartic::cli {

struct Subcommand {
    CLI::App* app = nullptr;
    std::function<void()> run;
};

// Diagnostics of experiment files, one per line, each naming FILE:LINE:COL: printed as
// they are, exit status 2.
class InputProblems : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// run wrote every file but some comparison failed its tolerance (each already named on
// stderr): exit status 3.
class ComparisonsFailed : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

Subcommand add_params(CLI::App& app);      // params.cpp
Subcommand add_solve(CLI::App& app);       // solve.cpp
Subcommand add_spacecraft(CLI::App& app);  // spacecraft.cpp
Subcommand add_run(CLI::App& app);         // experiments.cpp
Subcommand add_check(CLI::App& app);       // experiments.cpp
Subcommand add_new(CLI::App& app);         // experiments.cpp
Subcommand add_recipe(CLI::App& app);      // experiments.cpp

}  // namespace quartic::cli
