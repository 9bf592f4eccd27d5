// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// kind: inertia_modulation (sec:spacecraft, "Parity selection gives engineering
// leverage", B): a tumbling body whose masses move on a schedule, integrated by RK4 of
// I ω' = −İ ω − ω × (I ω), with its taxonomy at every instant (core/inertia_modulation.hpp).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/inertia_modulation.hpp"
#include "render3d/camera.hpp"
#include "report/diagnostics.hpp"
#include "report/kinds/animation.hpp"
#include "report/kinds/kind.hpp"

namespace quartic::report {

// One body, a row of the figure: a family of body_family.hpp (its masses), ω(0) and the
// schedule of its parameter.
struct ModulationRow {
    std::string label;
    core::Sweep sweep = core::Sweep::tip_mass_pair;
    core::Vec3 moments{};   // the base body
    int axis = 1;           // the body axis the masses move along
    double mass = 0;        // the point mass, or each rod / tip mass
    double hub_radius = 0;  // rods, tip_masses
    core::Vec3 omega{};     // ω(0)
    std::vector<core::Deployment> schedule;
    double t_end = 0;
    // The instants of the row's filmstrip (view_times_of: by default the middles of the
    // stretch before the first segment, of the deployment and of the stretch after it).
    std::vector<double> view_times;
    Position position;

    core::ShapeSchedule shape() const;
};

struct InertiaModulationSpec {
    static constexpr std::string_view name = "inertia_modulation";
    static constexpr FigureSize default_size{12, 7.5};
    static const KeyTable<InertiaModulationSpec>& keys();

    std::vector<ModulationRow> rows;  // 1..4
    int samples = 2001;               // per row, over [0, t_end], besides every t0 and t1
    double dt = 0;                    // the RK4 step; 0: from the body (read.cpp)
    double separatrix_tolerance = 1e-12;
    // A flip is a sign change of L_mid between extremes of |L_mid|/|L| at least this
    // (core::flip_times): 1/√2, the intermediate axis within 45° of ±L (docs/design.md §2,
    // "Inertia modulation").
    double flip_level = 0.70710678118654752;
    bool filmstrip = true;                   // a row of 3D views under each row's panels
    std::vector<AnimationFormat> animation;  // none by default
    int animation_frames = 120;
    int animation_fps = 30;
    int animation_width = 960;   // pixels
    int animation_height = 540;  // pixels
};

// The filmstrip has three views a row, one under each panel.
inline constexpr int views_per_row = 3;
std::vector<double> view_times_of(const ModulationRow& row);

void read_spec(MapReader& top, InertiaModulationSpec& spec);
Work work(const InertiaModulationSpec& spec, const FigureSettings& figure);

// The step a row runs with: the spec's, or the smaller of the torque-free default
// step at the start and at each segment's end shape, halved.
double row_step(const InertiaModulationSpec& spec, const ModulationRow& row);

// The fixed tolerances of the checks (issue-given; they do not follow `tolerance`).
inline constexpr double L_drift_tolerance = 1e-10;
inline constexpr double energy_balance_tolerance = 1e-9;
inline constexpr double after_error_tolerance = 1e-9;

struct ModulationSegment {
    core::Deployment deployment;
    core::InstantTaxonomy before, after;  // at t0 and at t1
    // After t1 until the next segment (or t_end): the largest |L_mid|/|L| of the
    // torque-free orbit from the state at t1 (core::flip_amplitude); where it reaches the
    // flip level, the mean spacing of the sign changes of the intermediate rate from RK4
    // (NaN with fewer than three) and T/2 of the shape and state at t1; NaN both where the
    // state no longer flips.
    double flip_amplitude = 0;
    double flip_interval_rk4 = 0, flip_interval_exact = 0;
};

namespace detail {
struct AttitudeSolution;  // the body drawn in 3D (kinds/attitude/view.hpp)
}  // namespace detail

struct ModulationRowResult {
    std::vector<double> t;
    // Body to inertial from RK4 with ω (core::rk4_modulated_body): R(t) I(t) ω(t) = |L| e_Z.
    std::vector<core::Quaternion> orientation;
    std::shared_ptr<const detail::AttitudeSolution> view;  // with a filmstrip or animation
    render3d::Camera camera;                               // of every view of the row
    std::vector<std::size_t> view_samples;                 // the filmstrip's samples
    std::vector<core::Vec3> omega, moments;
    std::vector<double> work;  // ∫ −½ ωᵀ İ ω dt from RK4
    std::vector<core::InstantTaxonomy> taxonomy;
    std::vector<double> flips;  // core::flip_times at the spec's flip_level
    std::vector<ModulationSegment> segments;
    double dt = 0;
    double L_drift = 0;         // max | |Iω|(t) − |Iω|(0) | / |Iω|(0)
    double energy_balance = 0;  // max |E(t) − E(0) − W(t)| / E(0)
    double energy_change = 0;   // (E(t_end) − E(0)) / E(0)
    double after_error = 0;     // max |ω_exact − ω_RK4| / |ω(t1)| after the last segment
};

struct InertiaModulationResult {
    std::vector<ModulationRowResult> rows;
};

InertiaModulationResult compute(const Experiment& e, const InertiaModulationSpec& spec);
Json figure_data(const Experiment& e, const InertiaModulationSpec& spec,
                 const InertiaModulationResult& r);
std::vector<Metric> figure_metrics(const Experiment& e, const InertiaModulationSpec& spec,
                                   const InertiaModulationResult& r);
plot::Figure draw(const Experiment& e, const InertiaModulationSpec& spec,
                  const InertiaModulationResult& r, const plot::Style& style);

// The animation capability (kinds/animation.hpp, animation.cpp): per row the 3D view and
// ω(t) traced up to the frame's time, t_k = k t_end / (frames − 1) of each row.
std::optional<AnimationPlan> animation(const InertiaModulationSpec& spec);
void set_animation(InertiaModulationSpec& spec, const std::vector<AnimationFormat>& formats);
plot::Figure animation_frame(const Experiment& e, const InertiaModulationSpec& spec,
                             const InertiaModulationResult& r, const plot::Style& style, int k);

}  // namespace quartic::report
