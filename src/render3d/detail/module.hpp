// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The GL module, quartic_render3d_gl.so, loaded once per process on the first render
// (plugin/loader.hpp; renderer.cpp holds it).
#include <string>
#include <vector>

namespace quartic::render3d::detail {

inline constexpr const char* module_file_name = "quartic_render3d_gl.so";
inline constexpr const char* module_env_var = "QUARTIC_RENDER3D_MODULE";

// Where to look, in order (plugin/loader.hpp): the environment override alone when set,
// else the installed place relative to the executable, then (for the build tree's
// programs) the build tree's copy.
std::vector<std::string> module_candidates();

}  // namespace quartic::render3d::detail
