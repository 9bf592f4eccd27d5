// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// "Fast start" for an MP4 in memory: the index (moov) moved in front of the media data
// (mdat), as `ffmpeg -movflags +faststart` does, so that a player reading the file over
// HTTP can start before it has it all. libavformat's own faststart reopens the output by
// its URL, which an in-memory AVIOContext does not have, hence this.
#include <string>

namespace quartic::video::detail {

// ftyp, ..., mdat, moov  ->  ftyp, moov, ..., mdat, with every chunk offset (stco, co64
// in moov/trak/mdia/minf/stbl) moved by the size of moov. Returns the input unchanged when
// it is not of that shape (moov already first, several moov, boxes after moov) or an
// offset would overflow its 32-bit stco entry.
std::string faststart(const std::string& mp4);

}  // namespace quartic::video::detail
