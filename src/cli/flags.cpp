// SPDX-License-Identifier: BSD-3-Clause
#include "cli/flags.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/text.hpp"

namespace quartic::cli {

void ValueFlags::add_text(CLI::App& app, std::string name, std::string value_name,
                          std::string description, std::size_t slot) {
    app.add_option_function<std::string>(
           name, [this, slot](const std::string& text) { texts_[slot] = text; },
           std::move(description))
        ->type_name(std::move(value_name));
}

void ValueFlags::add_number(CLI::App& app, api::Param<double>& p, std::string name,
                            std::string value_name, std::string description) {
    add(app, p, std::move(name), std::move(value_name), std::move(description),
        [](std::string_view flag, std::string_view text) { return read_finite(flag, text); });
}

void ValueFlags::read() const {
    for (const auto& read : reads_) read();
}

std::vector<const CLI::App*> subcommands(const CLI::App& app) {
    return app.get_subcommands([](const CLI::App*) { return true; });
}

std::vector<std::string> flag_names(const CLI::Option& opt) {
    std::vector<std::string> out;
    for (const auto& s : opt.get_snames()) out.push_back("-" + s);
    for (const auto& l : opt.get_lnames()) out.push_back("--" + l);
    return out;
}

std::vector<std::string> flag_names(const CLI::App& app, Flags which) {
    std::vector<std::string> out;
    for (const CLI::Option* opt : app.get_options()) {
        if (which == Flags::taking_values && opt->get_expected_min() < 1) continue;  // --quiet
        for (auto& n : flag_names(*opt)) out.push_back(std::move(n));
    }
    return out;
}

void add_equation_flags(CLI::App& app, ValueFlags& flags, api::EquationArgs& f) {
    // σ and γ read as numbers; the api refuses any but -1, 0 and 1 with the same words.
    const auto sign = [](std::string_view flag, std::string_view text) {
        return read_finite(flag, text, "-1, 0 or 1");
    };
    flags.add(app, f.sigma, "--sigma", "S", "backbone: sign of the quartic term, -1, 0 or 1", sign);
    flags.add(app, f.gamma, "--gamma", "G", "backbone: sign of the quadratic term, -1, 0 or 1",
              sign);
    flags.add_number(app, f.epsilon, "--epsilon", "E", "backbone: energy epsilon");
    flags.add_number(app, f.c4, "--c4", "A", "physical: U = c4 x^4 + c2 x^2");
    flags.add_number(app, f.c2, "--c2", "B", "physical: U = c4 x^4 + c2 x^2");
    flags.add_number(app, f.energy, "--energy", "E", "physical: energy E");
    f.x0.name = "--x0";
    f.v0.name = "--v0";
    if (f.with_state) {
        flags.add_number(app, f.x0, "--x0", "X", "initial position (instead of the energy)");
        flags.add_number(app, f.v0, "--v0", "V", "initial velocity (with --x0)");
    }
}

void add_body_flags(CLI::App& app, ValueFlags& flags, api::Param<std::vector<double>>& inertia,
                    api::Param<std::vector<double>>& omega) {
    flags.add(app, inertia, "--inertia", "I1,I2,I3", "principal moments, any order", read_list);
    flags.add(app, omega, "--omega", "W1,W2,W3", "angular velocity at t = 0", read_list);
}

void add_time_flags(CLI::App& app, ValueFlags& flags, api::TimeArgs& f, bool with_step) {
    flags.add(app, f.t, "--t", "T1,T2,...", "sample times, comma-separated", read_list);
    flags.add_number(app, f.t_end, "--t-end", "T", "sample from 0 to T inclusive (with --samples)");
    flags.add(app, f.samples, "--samples", "N", "number of samples, at least 2 (with --t-end)",
              [](std::string_view flag, std::string_view text) {
                  // Not an integer, or one beyond 64 bits: refused as out of the range.
                  return read_integer(flag, text,
                                      fmt::format("an integer from 2 to {}", api::max_samples));
              });
    if (!with_step) return;
    flags.add_number(app, f.dt, "--dt", "H",
                     "RK4 step (default: one that keeps the error near 1e-10)");
}

}  // namespace quartic::cli
