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

#include "core/body_family.hpp"
#include "core/harmonic_map.hpp"
#include "core/rigid_body.hpp"
#include "core/taxonomy.hpp"
#include "report/diagnostics.hpp"

namespace quartic::report {

struct YamlNode;

enum class ExperimentKind {
    archetypes,
    validation,
    separatrix,
    wick,
    spacecraft,
    harmonic_map,
    flip_timing,
};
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

// ----- kind: spacecraft (Fig. 2, sec:spacecraft) ----------------------------------------

enum class SpacecraftRow { time, spectrum };
std::string_view to_string(SpacecraftRow row);

// One torque-free body, a column of the figure. Either the paper's normalized form
// (C1 and the period T, C3 < C1 from the root finder: y(0) = (√C1, 0, √C3), drawn in the
// scaled rates y of eq:asym_euler) or moments and ω(0) (drawn in ω). Either way
// `inertia` and `omega0` are the body to solve and integrate.
struct SpacecraftColumn {
    std::string label;
    bool normalized = false;
    double C1 = 0;           // normalized: as given
    double C3 = 0;           // normalized: C1 k²
    double k = 0;            // normalized: sqrt(C3/C1)
    double T = 0;            // the body's period (eq:Dzhanibekov_period)
    core::Vec3 inertia{};    // as given (normalized: I1 > I2 > I3, default (8, 5, 3))
    core::Vec3 omega0{};
    core::Branch branch = core::Branch::c1_greater;
    Position position;       // of the column in the file
};

struct SpacecraftSpec {
    std::vector<SpacecraftColumn> columns;  // 1..6
    std::vector<SpacecraftRow> rows{SpacecraftRow::time, SpacecraftRow::spectrum};
    bool envelopes = true;           // the continuum kernels through the lines
    bool numerical_spectrum = true;  // RK4's Fourier coefficients over the lines
    Interval frequency_range{0, 4};  // the spectrum panels' frequency axis
    Interval weight_range{1e-3, 10}; // the spectrum panels' (logarithmic) weight axis
    double periods = 1;              // time panels: periods drawn
    int samples = 400;               // time panels: points of the RK4 lines
    int markers = 33;                // time panels: spectral dots
    int fourier_samples = 512;       // RK4 samples per period for the Fourier projection
    long rk4_steps = 32768;          // RK4 steps per period
    double relative_tolerance = 1e-6;  // relative agreement of the significant harmonics
};

// ----- kind: harmonic_map (sec:spacecraft, parity selection) ---------------------------

// A family of bodies swept over one parameter (core/body_family.hpp).
struct FamilySpec {
    core::Sweep sweep = core::Sweep::moving_mass;
    core::Vec3 moments{};   // the base body (energy_ratio: the body)
    int axis = 3;           // moving_mass, rods, tip_masses: the body axis 1..3
    double mass = 0;        // the point mass, or each rod / tip mass
    double hub_radius = 0;  // rods, tip_masses
    core::SpinHold hold = core::SpinHold::momentum;
    core::Vec3 spin{};      // ω (hold omega) or h = I ω (hold momentum)
    double momentum = 1;    // energy_ratio: |L|
    Interval range;         // distance, length, or energy ratio 2 E I2 / L²
    Position position;

    core::BodyFamily family() const;
};

struct HarmonicMapSpec {
    FamilySpec family;
    int samples = 201;  // parameter grid points
    std::vector<core::StructuralMode> modes;  // 0..32
    int max_harmonic = 15;
    double threshold = 1e-3;  // crossing weight relative to the member's largest
    std::optional<Interval> frequency_range;  // absent: from the lines drawn
};

// ----- kind: flip_timing -----------------------------------------------------------------

struct FlipTimingSpec {
    double C1 = 1;
    core::Vec3 moments{8, 5, 3};
    Interval distance_range{1e-8, 0.5};  // δ = 1 - C3/C1, on a log grid
    int samples = 25;
    double level = 0.9;  // the plateau: |ω2| >= level · max|ω2|
    bool rk4 = true;
    long rk4_steps = 16384;  // per period
};

using ExperimentSpec = std::variant<ArchetypesSpec, ValidationSpec, SeparatrixSpec, WickSpec,
                                    SpacecraftSpec, HarmonicMapSpec, FlipTimingSpec>;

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
