// SPDX-License-Identifier: BSD-3-Clause
#include "video/animation.hpp"

#include "video/error.hpp"

namespace quartic::video {

void check_frame(const char* who, const Frame& frame, int index, int width, int height) {
    const std::string where = std::string(who) + "::add: frame " + std::to_string(index);
    if (frame.argb == nullptr) throw Error(where + ": null pixels");
    if (frame.width != width || frame.height != height)
        throw Error(where + " is " + std::to_string(frame.width) + "x" +
                    std::to_string(frame.height) + ", expected " + std::to_string(width) + "x" +
                    std::to_string(height));
    if (frame.stride < 4 * std::ptrdiff_t(width))
        throw Error(where + ": stride " + std::to_string(frame.stride) +
                    " bytes is less than 4 x width " + std::to_string(width));
}

}  // namespace quartic::video
