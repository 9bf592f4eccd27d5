// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// x264 writes its version and every setting as text ("x264 - core 164 r3095 ... options:
// cabac=1 ref=1 ...") into an SEI message of the first access unit, with no option to
// leave it out. It says which build made the file and nothing a player needs, so the
// writer drops it.
#include <cstddef>
#include <cstdint>

namespace quartic::video::ffmpeg {

// Removes, in place, every SEI NAL unit (type 6) carrying x264's user-data UUID
// (dc45e9bd-e6d9-48b7-962c-d820d923eeef) from an H.264 access unit, Annex B (start codes)
// or length-prefixed (4 bytes, as in MP4); returns the new size.
std::size_t drop_x264_version_sei(std::uint8_t* data, std::size_t size);

}  // namespace quartic::video::ffmpeg
