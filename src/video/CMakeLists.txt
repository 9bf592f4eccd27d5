# SPDX-License-Identifier: BSD-3-Clause
# Animations: GIF and MP4 writers behind one interface (animation.hpp), in two parts so
# that a program that never writes an MP4 never links libav* (linking them costs ~70 ms of
# start-up and 17 MB, docs/design.md §4):
#   quartic_video      the GIF writer (giflib, which costs nothing at start-up), the
#                      Mp4Encoder API and the loader that opens the module on the first
#                      encoder (no libav*);
#   quartic_video_mp4  libx264 through libavcodec into an MP4 from libavformat, a MODULE
#                      exporting one C factory, built when QUARTIC_BUILD_VIDEO is on and
#                      libav* is found: without it the program runs, and an MP4 is refused
#                      at run time with what is missing.
if(QUARTIC_BUILD_VIDEO)
  pkg_check_modules(LIBAV IMPORTED_TARGET libavformat libavcodec libavutil)
endif()

add_library(quartic_video STATIC
  animation.cpp
  gif.cpp
  detail/gif_frame.cpp
  detail/gif_lzw.cpp
  detail/gif_palette.cpp
  mp4.cpp
  detail/faststart.cpp
  detail/yuv.cpp
)
add_library(quartic::video ALIAS quartic_video)
quartic_layer(quartic_video video)
target_link_libraries(quartic_video PRIVATE quartic::plugin fmt::fmt)
# Animated GIF (gif.cpp): giflib 5.2.
pkg_check_modules(GIFLIB REQUIRED IMPORTED_TARGET GLOBAL libgif)
target_link_libraries(quartic_video PRIVATE PkgConfig::GIFLIB)
set_target_properties(quartic_video PROPERTIES POSITION_INDEPENDENT_CODE ON)
quartic_module(quartic_video_mp4 LAYER video LOADER quartic_video OPTION QUARTIC_BUILD_VIDEO
  FOUND "${LIBAV_FOUND}"
  MISSING "libavformat, libavcodec, libavutil (libavformat-dev, libavcodec-dev)"
  MACRO_PREFIX QUARTIC_VIDEO
  SOURCES ffmpeg/sei.cpp ffmpeg/av_log.cpp ffmpeg/mp4_writer.cpp ffmpeg/module.cpp
  LINK PkgConfig::LIBAV)
set(quartic_video_mp4_BUILT ${quartic_video_mp4_BUILT} PARENT_SCOPE)
