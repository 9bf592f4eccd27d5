# A helper the tests run as a child process: it links quartic_plot and the MP4 loader,
# never libav*.
add_executable(video_probe probe.cpp)
target_link_libraries(video_probe PRIVATE quartic_plot quartic_video quartic_test_support)

# Independent readers: ffprobe and ffmpeg (Debian's ffmpeg package) as child processes.
add_executable(video_tests test_mp4.cpp test_process.cpp)
target_link_libraries(video_tests PRIVATE quartic_plot quartic_video quartic_test_support catch_main Catch2::Catch2)
target_compile_definitions(video_tests PRIVATE
  VIDEO_PROBE="$<TARGET_FILE:video_probe>"
  VIDEO_MODULE="$<TARGET_FILE:quartic_video_mp4>"
  INSTALL_BINDIR="${CMAKE_INSTALL_BINDIR}" INSTALL_MODULEDIR="${QUARTIC_INSTALL_MODULEDIR}")
add_dependencies(video_tests video_probe)
quartic_discover_tests(video_tests)
