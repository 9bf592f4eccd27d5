#pragma once
// The flags the numeric subcommands share, and how their values combine: the equation
// in the backbone form (--sigma --gamma --epsilon, eq:quartic_backbone) or the physical
// form (--c4 --c2 --energy, eq:quartic_physical), an initial state (--x0 --v0), and
// the sample times (--t, or --t-end with --samples) with the RK4 step (--dt).
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/spectral.hpp"
#include "core/taxonomy.hpp"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace quartic::cli {

// One value flag. CLI11 stores its text; the readers below convert it strictly.
struct Flag {
    std::string name;  // "--sigma"
    std::string text;
    CLI::Option* option = nullptr;
    bool given() const;
};
void add_value_flag(CLI::App& app, Flag& flag, std::string name, std::string value_name,
                    std::string description);

// The names of every flag of `app` that takes a value.
std::vector<std::string> value_flag_names(const CLI::App& app);

struct EquationFlags {
    Flag sigma, gamma, epsilon, c4, c2, energy, x0, v0;
    bool with_state = false;  // --x0/--v0 registered (solve)
};
void add_equation_flags(CLI::App& app, EquationFlags& f, bool with_state);

struct Equation {
    core::Quartic u;
    bool backbone = false;
    std::optional<double> energy;                // E; the backbone's ε maps to E = ε
    std::optional<std::array<double, 2>> state;  // (x0, v0)
    std::string energy_flag;                     // "--epsilon" or "--energy"
    std::string state_flag = "--x0";
};
// Throws UsageError for a missing, mixed or malformed flag and for an energy below the
// potential minimum.
Equation read_equation(const EquationFlags& f);

// A bound motion whose parameters leave the doubles (core::overflowing_fields, and the
// extra fields named by the caller) is bad input: throws UsageError naming the flags of
// the equation and the fields, never a result with null or NaN (docs/design.md §3).
void refuse_overflow(const Equation& eq, const core::SpectralParams& p,
                     std::vector<std::string_view> more = {});

struct TimeFlags {
    Flag t, t_end, samples, dt;
};
void add_time_flags(CLI::App& app, TimeFlags& f);

// The sample times: --t T1,T2,... as given, or --samples N points from 0 to --t-end T
// inclusive. Empty optional when no time flag is given.
std::optional<std::vector<double>> read_times(const TimeFlags& f);

// --dt when given: a positive finite step of at most max_dt (the YAML cap of dt).
std::optional<double> read_dt(const TimeFlags& f);

// Refuses a step that would take more than max_rk4_steps to reach the latest time.
void check_step_count(const TimeFlags& f, const std::vector<double>& times, double dt);
inline constexpr double max_rk4_steps = 1e9;
inline constexpr double max_dt = 0.1;
inline constexpr long long max_samples = 1'000'000;

}  // namespace quartic::cli
