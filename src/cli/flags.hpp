#pragma once
// The command's value flags: each fills one argument of the command layer (api/), whose
// name is the flag's, with its text as given; the api reads and checks it.
#include <string>
#include <vector>

#include "api/equation.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace quartic::cli {

// Registers arg.name on app as a flag taking one value (shown as value_name); when given,
// its text goes to arg.text.
void add_value_flag(CLI::App& app, api::Arg& arg, std::string value_name, std::string description);

// The names of every flag of `app` that takes a value.
std::vector<std::string> value_flag_names(const CLI::App& app);

// --sigma --gamma --epsilon --c4 --c2 --energy, and --x0 --v0 when f.with_state.
void add_equation_flags(CLI::App& app, api::EquationArgs& f);

// --t --t-end --samples --dt.
void add_time_flags(CLI::App& app, api::TimeArgs& f);

}  // namespace quartic::cli
