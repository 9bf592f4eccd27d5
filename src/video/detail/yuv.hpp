// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Cairo ARGB32 (premultiplied) to 8-bit YUV 4:2:0, BT.709 limited range ("tv": Y 16..235,
// Cb/Cr 16..240), the colours H.264 players assume for HD video when the stream says so
// (the encoder tags it). By hand rather than libswscale: a few lines, exact integer
// arithmetic, and nothing to pin down for bit-exactness.
#include <cstddef>
#include <cstdint>

namespace quartic::video::detail {

struct YuvPlanes {
    std::uint8_t* y;
    std::uint8_t* u;
    std::uint8_t* v;
    int y_stride, u_stride, v_stride;  // bytes
};

// width and height even. Translucent pixels are composited onto background (0x..RRGGBB);
// each chroma sample is the mean of its 2x2 block's colour.
void argb_to_yuv420(const std::uint32_t* argb, std::ptrdiff_t stride, int width, int height,
                    std::uint32_t background, const YuvPlanes& out);

}  // namespace quartic::video::detail
