// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// kind: attitude (docs/design.md §2, "Attitude of a torque-free body"): the exact attitude
// of one to three torque-free bodies drawn in 3D. A filmstrip of each body at N instants
// (its principal axes as arrows in the colours of Fig. 2, the angular momentum L fixed in
// space, a faint trail of one axis tip), an optional row of ω1, ω2, ω3(t) with a marker
// at each instant, and optionally animations (GIF, MP4) of the same motion.
//
// Each body is given by its moments or by a shape (a box, Dzhanibekov's T-handle, a bus
// with two solar panels) whose moments core/shapes.hpp computes; the body drawn is the
// one whose dynamics are computed: the shape's own solids, or for bare moments the
// uniform box of unit mass with those moments.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/rigid_body.hpp"
#include "core/shapes.hpp"
#include "report/diagnostics.hpp"
#include "report/kinds/kind.hpp"

namespace quartic::report {

enum class AttitudeShape { moments, box, t_handle, spacecraft };
std::string_view to_string(AttitudeShape s);  // "moments", "box", "t_handle", "spacecraft"

enum class AttitudeArrangement { rows, columns };  // bodies one under another, or side by side
std::string_view to_string(AttitudeArrangement a);

enum class AnimationFormat { gif, mp4 };
std::string_view to_string(AnimationFormat f);  // "gif", "mp4"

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
Work work(const AttitudeSpec& spec);
BuiltFigure build_figure(const Experiment& e, const AttitudeSpec& spec, const plot::Style& style);

}  // namespace quartic::report
