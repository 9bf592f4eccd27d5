#pragma once
// Experiments: what one YAML file asks the report to draw, checked against the schema
// (templates/SCHEMA.md) and the physics before anything is computed.
//
//   const Experiment e = load_experiment("figures/validation-oscillatory.yaml");
//   if (const auto* v = std::get_if<ValidationSpec>(&e.spec)) ...
//
// load_experiment throws InputError carrying every diagnostic of the file.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/taxonomy.hpp"
#include "report/diagnostics.hpp"

namespace quartic::report {

struct YamlNode;

enum class ExperimentKind { archetypes, validation, separatrix, wick };
std::string_view to_string(ExperimentKind kind);

struct Interval {
    double lo = 0;
    double hi = 0;
    friend bool operator==(Interval, Interval) = default;
};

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
};

// The nine archetypes (σ, γ) and their potentials V(q) (eq:quartic_backbone).
struct ArchetypesSpec {
    Interval q_range{-1.5, 1.5};
    Interval v_range{-1, 1};  // vertical range of V
    int samples = 400;
};

struct State {
    double x0 = 0;
    double v0 = 0;
};

// One periodic motion to compare, spectral series against RK4.
struct ValidationCase {
    std::string label;       // empty unless given
    core::Quartic quartic;   // given by (sigma, gamma): c4 = σ/2, c2 = γ
    bool backbone = false;   // given by (sigma, gamma); energy is then ε
    double energy = 0;       // E (ε for a backbone case)
    std::optional<State> start;  // absent: the paper's canonical initial condition
    core::Classification kind;   // a bound periodic regime: odd, even_dc or harmonic
    Position position;           // of the case in the file
};

struct ValidationSpec {
    std::vector<ValidationCase> cases;  // 1..48
    double periods = 1;
    int samples = 400;  // line points per panel
    int markers = 33;   // RK4 dots per panel
    std::optional<double> dt;  // RK4 step; absent: the core's default
    int columns = 3;
};

// A separatrix motion, (+1,-1) at ε = 0 or (-1,+1) at ε = 1/2 (eq:spectral_sep).
struct SeparatrixCase {
    std::string label;
    core::Quartic quartic;
    bool backbone = false;
    core::Archetype archetype;  // (+1,-1) or (-1,+1)
    Position position;
};

struct SeparatrixSpec {
    std::vector<SeparatrixCase> cases;  // 1..8
    double t_end = 8;
    int samples = 400;
    int markers = 33;
    std::optional<double> dt;
};

// The Wick rotation (0,+1) -> (0,-1) (Discussion): real-time amplitude² ε; the
// imaginary-time bounce uses -ε, the transit +ε.
struct WickSpec {
    Interval t_range{-4, 4};
    Interval y_range{-4, 4};
    double energy = 1;
    int samples = 400;
    int markers = 33;
};

using ExperimentSpec = std::variant<ArchetypesSpec, ValidationSpec, SeparatrixSpec, WickSpec>;

struct Experiment {
    ExperimentKind kind = ExperimentKind::archetypes;
    std::string name;                 // file name without extension: NAME.png
    std::filesystem::path file;       // as given
    std::filesystem::path directory;  // the file's directory
    FigureSettings figure;
    ExperimentSpec spec;
};

// Reads, validates and checks the physics of one experiment file.
Experiment load_experiment(const std::filesystem::path& file);

// The same from a parsed tree; `file` names the source and anchors relative paths.
Experiment experiment_from_yaml(const YamlNode& root, const std::filesystem::path& file);

}  // namespace quartic::report
