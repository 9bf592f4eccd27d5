// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The exception types of the video layer.
#include <stdexcept>

namespace quartic::video {

// Thrown for unusable parameters (odd or out-of-range sizes, frame rates, CRF, preset),
// misuse (no frames, adding after finish) and any failure inside libav*. The message names
// the function and the offending value, e.g. "video::Mp4Encoder: width 961 is odd ...".
class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The MP4 module (quartic_video_mp4) could not be found or loaded; the message lists every
// path tried. A caller may catch this one to fall back to a GIF.
class ModuleError : public Error {
public:
    using Error::Error;
};

}  // namespace quartic::video
