// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// kind: attitude (docs/design.md §2, "Attitude of a torque-free body"): the exact attitude
// of one to three torque-free bodies drawn in 3D. A filmstrip of each body at N instants
// (its principal axes as arrows in the colours of Fig. 2, the angular momentum L fixed in
// space, a faint trail of one axis tip), an optional row of ω1, ω2, ω3(t) with a marker
// at each instant, and optionally animations (GIF, MP4) of the same motion: the first
// kind with the animation capability (kinds/animation.hpp).
//
// Each body is given by its moments or by a shape (a box, Dzhanibekov's T-handle, a bus
// with two solar panels) whose moments core/shapes.hpp computes; the body drawn is the
// one whose dynamics are computed: the shape's own solids, or for bare moments the
// uniform box of unit mass with those moments.
//
//   read.cpp       the key table, the reader, work
//   figure.cpp     compute (the solutions, the panels, RK4 against the exact attitude),
//                  figure_data, figure_metrics, draw (the filmstrip)
//   animation.cpp  animation, set_animation, animation_frame
//   view.hpp       the 3D view of a body, shared by the filmstrip and the frames
#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/attitude.hpp"
#include "core/rigid_body.hpp"
#include "core/shapes.hpp"
#include "render3d/camera.hpp"
#include "report/diagnostics.hpp"
#include "report/kinds/animation.hpp"
#include "report/kinds/kind.hpp"

namespace quartic::report {

enum class AttitudeShape { moments, box, t_handle, spacecraft };
std::string_view to_string(AttitudeShape s);  // "moments", "box", "t_handle", "spacecraft"

enum class AttitudeArrangement { rows, columns };  // bodies one under another, or side by side
std::string_view to_string(AttitudeArrangement a);

// One body of the figure, read and checked: it has a finite period.
struct AttitudeBody {
    std::string label;
    AttitudeShape shape = AttitudeShape::moments;
    // The moments along the body axes x, y, z (the user's axes 1, 2, 3) and the solids
    // drawn. Bare moments: one box of unit mass with edges sqrt(6 (I_j + I_k - I_i))
    // (a zero edge, I_i = I_j + I_k, is a flat plate).
    core::ShapeBody body;
    double mass = 0;                   // box: as given
    core::Vec3 box{};                  // box: edges a, b, c
    core::CylinderSpec handle, shaft;  // t_handle: as given
    core::BoxSpec bus;                 // spacecraft: as given
    core::PanelSpec panels;            // spacecraft: as given (axis 0-based)
    core::Vec3 omega0{};               // ω(0) in the body axes
    double T = 0;  // the period (eq:Dzhanibekov_period; symmetric top: 2π/|Ω|)
    core::Branch branch = core::Branch::c1_greater;
    bool symmetric_top = false;  // two equal moments: regular precession, drawn exactly
    Position position;           // of the body's mapping in the file
};

struct AttitudeSpec {
    static constexpr std::string_view name = "attitude";
    static constexpr FigureSize default_size{10, 4.5};
    static const KeyTable<AttitudeSpec>& keys();

    std::vector<AttitudeBody> bodies;  // 1..3
    int frames = 6;                    // 3D panels per body
    double periods = 1;                // the span of the filmstrip, in periods of each body
    int trail = 3;                     // principal axis whose tip leaves a trail; 0: none
    bool omega_row = true;             // the row of ω(t) under each filmstrip
    int samples = 400;                 // points of the ω lines per body
    AttitudeArrangement arrangement = AttitudeArrangement::rows;
    double azimuth = 35;                     // camera, degrees about L from the inertial X axis
    double elevation = 20;                   // camera, degrees above the plane normal to L
    std::optional<double> dt;                // the RK4 step; default: the core's choice
    std::vector<AnimationFormat> animation;  // none by default
    int animation_frames = 120;
    int animation_fps = 30;
    int animation_width = 960;   // pixels
    int animation_height = 540;  // pixels
    double animation_periods = 1;
};

void read_spec(MapReader& top, AttitudeSpec& spec);
Work work(const AttitudeSpec& spec, const FigureSettings& figure);

// The filmstrip's grid of panels (figure.cpp draws it, work counts its views): per body
// `rows_per` rows, its views and with omega_row its ω pieces; the bodies one under
// another (arrangement rows) or side by side (columns).
struct FilmstripGrid {
    int rows = 1, cols = 1, rows_per = 1;
};
FilmstripGrid filmstrip_grid(const AttitudeSpec& spec);

namespace detail {
struct AttitudeSolution;  // a body's exact attitude and the sizes drawn (view.hpp)
}  // namespace detail

// The exact attitude against RK4 (Euler's equations with the orientation quaternion,
// core::rk4_attitude) over the span of the filmstrip.
struct AttitudeCheck {
    double dt = 0;
    std::size_t samples = 0;
    double max_angle = 0;      // rad, of R_exactᵀ R_rk4
    double L_drift_exact = 0;  // max |R I ω - |L| e_Z| / |L| along the exact path
    double L_drift_rk4 = 0;    // the same along RK4
    double energy_drift = 0;   // RK4: max |E(t) - E(0)| / E(0)
    double norm_drift = 0;     // RK4: max ||q| - 1|
};

// A curve of ω1, ω2, ω3 (body axes x, y, z) against t.
struct OmegaCurve {
    std::vector<double> t;
    std::array<std::vector<double>, 3> omega;
};

// One panel of a body's filmstrip: its instant t_i = (i + ½) span / frames.
struct AttitudePanel {
    double t = 0;
    core::Matrix3 R{};   // body -> inertial at t
    core::Vec3 omega{};  // ω(t)
    OmegaCurve piece;    // the ω row: the span's step around t, t merged in
};

// The body in the animation (animation.cpp): over animation_periods, sampled once; a
// frame takes the samples up to its time.
struct AttitudeClip {
    double span = 0;
    std::vector<double> t;  // of frame k: k span / (animation_frames - 1)
    render3d::Camera camera;
    std::vector<double> trail_t;
    std::vector<render3d::Vec3> trail;  // the trail axis' tip at trail_t (inertial)
    OmegaCurve line;                    // `samples` points over the span
    double top = 0;                     // the ω axis' half height
};

struct AttitudeBodyResult {
    std::shared_ptr<const detail::AttitudeSolution> solution;
    render3d::Camera camera;  // of every panel of the body
    std::vector<double> trail_t;
    std::vector<render3d::Vec3> trail;  // the trail axis' tip from 0 to the last panel
    double top = 0;                     // the ω row's half height: 1.12 max |ω_i|
    std::vector<AttitudePanel> panels;
    AttitudeCheck check;
    std::optional<AttitudeClip> clip;  // when an animation is asked for
};

struct AttitudeResult {
    std::vector<AttitudeBodyResult> bodies;
};

AttitudeResult compute(const Experiment& e, const AttitudeSpec& spec);
Json figure_data(const Experiment& e, const AttitudeSpec& spec, const AttitudeResult& r);
std::vector<Metric> figure_metrics(const Experiment& e, const AttitudeSpec& spec,
                                   const AttitudeResult& r);
plot::Figure draw(const Experiment& e, const AttitudeSpec& spec, const AttitudeResult& r,
                  const plot::Style& style);

// The animation capability (kinds/animation.hpp, animation.cpp).
std::optional<AnimationPlan> animation(const AttitudeSpec& spec);
void set_animation(AttitudeSpec& spec, const std::vector<AnimationFormat>& formats);
plot::Figure animation_frame(const Experiment& e, const AttitudeSpec& spec, const AttitudeResult& r,
                             const plot::Style& style, int k);

}  // namespace quartic::report
