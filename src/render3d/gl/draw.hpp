// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Drawing one qr3d_frame with a thread's context.
#include "render3d/gl/context.hpp"
#include "render3d/module_abi.h"

#include <cstdint>

namespace quartic::render3d::gl {

// Draws the frame (opaque draws, then translucent ones blended in the given order) and
// reads the resolved pixels into rgba: bottom-up rows, premultiplied alpha. Throws
// std::runtime_error on any GL error.
void draw_frame(Context& context, const qr3d_frame& frame, std::uint8_t* rgba);

}  // namespace quartic::render3d::gl
