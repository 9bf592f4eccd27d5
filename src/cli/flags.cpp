#include "cli/flags.hpp"

#include <CLI/CLI.hpp>

namespace quartic::cli {

void add_value_flag(CLI::App& app, api::Arg& arg, std::string value_name, std::string description) {
    app.add_option_function<std::string>(
           arg.name, [&arg](const std::string& text) { arg.text = text; }, std::move(description))
        ->type_name(std::move(value_name));
}

std::vector<std::string> value_flag_names(const CLI::App& app) {
    std::vector<std::string> names;
    for (const CLI::Option* opt : app.get_options()) {
        if (opt->get_expected_min() < 1) continue;  // a switch such as --quiet
        for (const auto& lname : opt->get_lnames()) names.push_back("--" + lname);
        for (const auto& sname : opt->get_snames()) names.push_back("-" + sname);
    }
    return names;
}

void add_equation_flags(CLI::App& app, api::EquationArgs& f) {
    add_value_flag(app, f.sigma, "S", "backbone: sign of the quartic term, -1, 0 or 1");
    add_value_flag(app, f.gamma, "G", "backbone: sign of the quadratic term, -1, 0 or 1");
    add_value_flag(app, f.epsilon, "E", "backbone: energy epsilon");
    add_value_flag(app, f.c4, "A", "physical: U = c4 x^4 + c2 x^2");
    add_value_flag(app, f.c2, "B", "physical: U = c4 x^4 + c2 x^2");
    add_value_flag(app, f.energy, "E", "physical: energy E");
    if (f.with_state) {
        add_value_flag(app, f.x0, "X", "initial position (instead of the energy)");
        add_value_flag(app, f.v0, "V", "initial velocity (with --x0)");
    }
}

void add_time_flags(CLI::App& app, api::TimeArgs& f) {
    add_value_flag(app, f.t, "T1,T2,...", "sample times, comma-separated");
    add_value_flag(app, f.t_end, "T", "sample from 0 to T inclusive (with --samples)");
    add_value_flag(app, f.samples, "N", "number of samples, at least 2 (with --t-end)");
    add_value_flag(app, f.dt, "H", "RK4 step (default: one that keeps the error near 1e-10)");
}

}  // namespace quartic::cli
