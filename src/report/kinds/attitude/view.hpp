// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The 3D view of one torque-free body (kind attitude), shared by the filmstrip
// (figure.cpp) and the animation frames (animation.cpp): the body drawn from its shape's
// solids, rotated by the exact attitude R(t) (core/attitude.hpp), its principal axes as
// arrows in the colours of Fig. 2 (red, green, blue for the major, intermediate and
// minor axis), the angular momentum L along the inertial Z axis (fixed in space: up on
// screen), a faint tube along the path of one axis tip, and the labels of the arrows
// drawn by the plot layer with Pango at the positions render3d::project gives. Internal
// to the attitude kind.
//
//   const AttitudeSolution s(body);
//   const ViewSettings v = view_settings(spec, fit_camera(s, view_settings(spec), Rs, trail));
//   const core::Matrix3 R = s.attitude.rotation(t);
//   draw_view(ax, std::make_shared<const render3d::Scene>(attitude_scene(s, R, trail, v, style)),
//             view_labels(s, R, v, style), v.aspect, style);  // figures/view3d.hpp
#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/attitude.hpp"
#include "plot/figure.hpp"
#include "render3d/camera.hpp"
#include "render3d/scene.hpp"
#include "report/figures/view3d.hpp"
#include "report/kinds/attitude/spec.hpp"

namespace quartic::report::detail {

// A body solved for drawing: its exact attitude and the sizes of what is drawn.
struct AttitudeSolution {
    explicit AttitudeSolution(const AttitudeBody& b);

    AttitudeBody body;
    core::TorqueFreeAttitude attitude;
    std::array<int, 3> rank{};          // principal rank (1 major .. 3 minor) of body axis 0..2
    std::array<int, 3> axis_of_rank{};  // body axis (0..2) of ranks 1, 2, 3
    // The view is drawn in units of the body's own size (docs/design.md §2, "Polhodes"):
    // `unit` metres, the power of two at or below the solids' largest half extent, so that
    // a molecule and a planet are meshed and framed alike and the scaling is exact.
    // `solids` are the body's solids in those units, and so is every length below.
    double unit = 1;
    std::vector<core::Solid> solids;
    double radius = 0;  // of the smallest sphere about the centre holding the solids
    // Of the sphere about the centre holding the solids that contain the centre (a bus,
    // a box): the axis labels keep off it.
    double core_radius = 0;
    std::array<double, 3> arrow_length{};  // per body axis: its half extent plus 0.2 radius
    double L_length = 0;                   // longer than every axis arrow
    double view_radius = 0;                // what the camera frames: arrows and labels
    double max_rate = 0;                   // an upper bound of |ω(t)|: sqrt(2E / I_min)

    // The arrow tip of principal axis `rank` (1..3) in the inertial frame under R.
    render3d::Vec3 tip(const core::Matrix3& R, int rank) const;
};

struct ViewSettings {
    double azimuth = 35, elevation = 20;  // degrees
    int trail = 3;                        // principal axis; 0: none
    double aspect = 1;                    // width / height of the view
    render3d::Camera camera;              // fit_camera's, the same for every view of a body
};

// The spec's camera angles and trail in a square view, with that camera.
ViewSettings view_settings(const AttitudeSpec& spec, const render3d::Camera& camera = {});

// The camera of every view of a body: from the azimuth and elevation, L up on screen, at
// the distance and aim that fit everything drawn (the solids, the arrows, L and the
// labels) at each of the rotations shown (a filmstrip's frames, an animation's) and the
// `trail` drawn through them, with a 5% margin: the body as large as its panel allows
// without leaving it at any of them. Perspective, 28° vertical.
render3d::Camera fit_camera(const AttitudeSolution& s, const ViewSettings& v,
                            const std::vector<core::Matrix3>& rotations,
                            const std::vector<render3d::Vec3>& trail);
// The same at 97 instants of [0, span], no trail: every orientation the body takes there.
render3d::Camera fit_camera(const AttitudeSolution& s, const ViewSettings& v, double span);

// Times for the trail from 0 to t_end: steps short enough that a tip turns at most
// 0.06 rad between points, at most 2000 of them, t_end the last.
std::vector<double> trail_times(const AttitudeSolution& s, double t_end);

// The scene at rotation R with the trail through `trail` (inertial points, possibly
// empty).
render3d::Scene attitude_scene(const AttitudeSolution& s, const core::Matrix3& R,
                               const std::vector<render3d::Vec3>& trail, const ViewSettings& v,
                               const plot::Style& style);

// The same scene with `solids` drawn in place of s.solids: a body whose parts move in its
// frame (the masses of kind inertia_modulation at their positions of the instant), each
// solid in the view's units (in_view_units). The sizes that frame the view stay s's.
render3d::Scene attitude_scene(const AttitudeSolution& s, const std::vector<core::Solid>& solids,
                               const core::Matrix3& R, const std::vector<render3d::Vec3>& trail,
                               const ViewSettings& v, const plot::Style& style);

// Solids of the body's frame (metres, as AttitudeBody's) in the units s is drawn in.
std::vector<core::Solid> in_view_units(const AttitudeSolution& s, std::vector<core::Solid> solids);

// "L" beyond L's tip, then "1", "2", "3" beyond the axis tips, a label left out where it
// would overlap one already placed; all kept inside the view.
std::vector<ViewLabel> view_labels(const AttitudeSolution& s, const core::Matrix3& R,
                                   const ViewSettings& v, const plot::Style& style);

// The trail of principal axis `rank` at the given times (inertial tip positions).
std::vector<render3d::Vec3> tip_path(const AttitudeSolution& s, int rank,
                                     const std::vector<double>& times);

// The trail drawn at t with the body at R: the points of `trail` (tip_path at the sorted
// `times`) before t, then the tip of principal axis `rank` at R; none for rank 0.
std::vector<render3d::Vec3> trail_to(const AttitudeSolution& s, int rank,
                                     const std::vector<double>& times,
                                     const std::vector<render3d::Vec3>& trail, double t,
                                     const core::Matrix3& R);

// ω1, ω2, ω3 (body axes x, y, z) of the exact solution at the times t.
OmegaCurve omega_curve(const AttitudeSolution& s, std::vector<double> t);

// The largest |ω_i| of a curve.
double largest_rate(const OmegaCurve& c);

// A body as the filmstrip and the frames name it: its label, else "Body 2 (T-handle)" for
// the body at `index` 1.
std::string body_name(const AttitudeBody& b, int index);

// The name and the period: "T-handle, T = 15.54 s" (the unit for SI bodies); the markup (escaped) puts the period on
// a line of its own.
std::string body_title(const AttitudeBody& b, int index, bool markup);

// "major", "intermediate", "minor": principal rank 1, 2, 3.
std::string_view rank_role(int rank);

// "axis 2 (intermediate)": how every attitude figure names principal axis `rank`, its
// arrow and its ω curve alike (the YAML's x, y, z are mapped to them in the caption).
std::string axis_name(int rank);

// Whether a body is given in SI units: by its solids (kg, m; ω in rad/s, t in s), not by
// bare moments of no stated unit; a spec when every body is.
bool si_units(const AttitudeBody& b);
bool si_units(const AttitudeSpec& spec);

// "ω (rad/s)" for a spec in SI units, else the quantity alone.
std::string unit_label(const std::string& quantity, const AttitudeSpec& spec,
                       std::string_view unit);

// The body over the animation's span (animation.cpp), sampled once for every frame.
AttitudeClip animation_clip(const AttitudeSpec& spec, const AttitudeSolution& s);

}  // namespace quartic::report::detail
