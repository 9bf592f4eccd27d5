# SPDX-License-Identifier: BSD-3-Clause
# A helper the tests run as a child process: it links quartic_plot and the video layer (the
# GIF writer, the MP4 loader), never libav*.
add_executable(video_probe probe.cpp)
target_link_libraries(video_probe PRIVATE quartic_plot quartic_video quartic_test_support)

# Independent readers: giflib's decoder, ffprobe and ffmpeg (Debian's ffmpeg package) as
# child processes. The MP4 tests only when the MP4 module is built (test_process.cpp: those
# that need VIDEO_MODULE).
set(video_test_sources test_gif.cpp test_gif_frame.cpp test_gif_lzw.cpp test_process.cpp test_yuv.cpp)
if(quartic_video_mp4_BUILT)
  list(APPEND video_test_sources test_mp4.cpp)
endif()
add_executable(video_tests ${video_test_sources})
target_link_libraries(video_tests PRIVATE quartic_plot quartic_video quartic_test_support
  catch_main Catch2::Catch2 PkgConfig::GIFLIB)
target_compile_definitions(video_tests PRIVATE VIDEO_PROBE="$<TARGET_FILE:video_probe>"
  INSTALL_BINDIR="${CMAKE_INSTALL_BINDIR}" INSTALL_MODULEDIR="${QUARTIC_INSTALL_MODULEDIR}")
if(quartic_video_mp4_BUILT)
  target_compile_definitions(video_tests PRIVATE VIDEO_MODULE="$<TARGET_FILE:quartic_video_mp4>")
endif()
add_dependencies(video_tests video_probe)
quartic_discover_tests(video_tests)
