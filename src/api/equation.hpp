// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The arguments the numeric commands share, and how their values combine: the equation
// in the backbone form (sigma, gamma, epsilon: eq:quartic_backbone) or the physical form
// (c4, c2, energy: eq:quartic_physical), an initial state (x0, v0), and the sample
// times (t, or t_end with samples) with the RK4 step (dt).
//
//   EquationArgs a;
//   a.c4 = {"--c4", 1.0}; a.c2 = {"--c2", -1.0}; a.energy = {"--energy", -0.1};
//   const Equation eq = read_equation(a);  // eq.u = {1, -1}, *eq.energy = -0.1
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "api/arguments.hpp"
#include "core/spectral.hpp"
#include "core/taxonomy.hpp"

namespace quartic::api {

// Each argument named by its caller (arguments.hpp).
struct EquationArgs {
    Param<double> sigma{}, gamma{}, epsilon{}, c4{}, c2{}, energy{}, x0{}, v0{};
    bool with_state = false;  // x0/v0 accepted (solve)
};

struct Equation {
    core::Quartic u;
    bool backbone = false;
    std::optional<double> energy;                // E; the backbone's ε maps to E = ε
    std::optional<std::array<double, 2>> state;  // (x0, v0)
    std::string energy_name;                     // epsilon's or energy's
    std::string state_name;                      // x0's
    std::string state_names;                     // x0's and v0's: "--x0, --v0"
    std::string coefficient_names;               // "--sigma, --gamma" or "--c4, --c2"
};
// Throws UsageError for a missing, mixed or malformed argument and for an energy below
// the potential minimum.
Equation read_equation(const EquationArgs& f);

// A bound motion whose parameters leave the doubles (core::overflowing_fields, and the
// extra fields named by the caller) is bad input: throws UsageError naming the arguments
// of the equation and the fields, never a result with null or NaN (docs/design.md §3).
void refuse_overflow(const Equation& eq, const core::SpectralParams& p,
                     std::vector<std::string_view> more = {});

struct TimeArgs {
    Param<std::vector<double>> t{};
    Param<double> t_end{};
    Param<long long> samples{};
    Param<double> dt{};
};

// The sample times: t as given, or `samples` points from 0 to t_end inclusive. Empty
// optional when no time is given.
std::optional<std::vector<double>> read_times(const TimeArgs& f);
// The same, t's list moved out rather than copied (a million times from Python are 8 MB);
// f.t keeps its name, and its value is left empty.
std::optional<std::vector<double>> read_times(TimeArgs&& f);

// dt when given: a positive finite step of at most max_dt (the YAML cap of dt).
std::optional<double> read_dt(const TimeArgs& f);

// Refuses dt given when there is no RK4 reference to take it (rk4 false).
void refuse_unused_step(const TimeArgs& f, bool rk4);

// Refuses a step that would take more than max_rk4_steps to reach the latest time.
void check_step_count(const TimeArgs& f, const std::vector<double>& times, double dt);
inline constexpr double max_rk4_steps = 1e9;
inline constexpr double max_dt = 0.1;
inline constexpr long long max_samples = 1'000'000;

}  // namespace quartic::api
