// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// kind: inertia_modulation, the 3D view of a row's body (the attitude kind's renderer,
// kinds/attitude/view.hpp): a hub and the moving masses at their positions p(t), rotated
// by the attitude integrated along with ω (core::rk4_modulated_body), L fixed along the
// inertial Z axis. Shared by the filmstrip (draw.cpp) and the animation (animation.cpp).
#include <memory>
#include <vector>

#include "core/shapes.hpp"
#include "report/kinds/attitude/view.hpp"
#include "report/kinds/inertia_modulation/spec.hpp"

namespace quartic::report::detail {

// The solids of the body with its parameter at p, in the family's lengths: the hub, a
// box with the base moments' proportions (edges ∝ √(I_j + I_k − I_i)), its half edge
// along the masses' axis the hub radius, or a third of the masses' farthest reach R when
// the hub radius is 0; the masses as cubes of edge 0.28 R and the rods and arms as thin
// cylinders along the axis (a pair at ±, one for moving_mass).
std::vector<core::Solid> modulation_solids(const ModulationRow& row, double p);

// The body solved for drawing: its solids at the farthest reach of the schedule (which
// frame every view), the moments and ω at the start (the arrows' colours and numbers:
// the principal ranks at t = 0).
std::shared_ptr<const AttitudeSolution> modulation_view_body(const ModulationRow& row);

// The camera of every view of a row: the attitude kind's, fitted to the body at every
// orientation given.
render3d::Camera modulation_camera(const AttitudeSolution& s,
                                   const std::vector<core::Matrix3>& rotations);

// The view of the row's body at sample i: the masses at p(t_i), rotated by R(t_i), with
// `samples` a pixel (draw_view).
void draw_modulation_view(plot::Axes& ax, const ModulationRow& row, const ModulationRowResult& r,
                          std::size_t i, const plot::Style& style, int samples);

}  // namespace quartic::report::detail
