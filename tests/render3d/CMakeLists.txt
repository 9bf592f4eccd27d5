# SPDX-License-Identifier: BSD-3-Clause
# Scenes shared by the tests and the probe.
add_library(render3d_test_scenes STATIC sample_scene.cpp)
target_link_libraries(render3d_test_scenes PUBLIC quartic_render3d)

# A tiny helper the tests run as a child process (fresh environment, fresh process):
# render3d_probe hash | time FRAMES | module | maps.
add_executable(render3d_probe probe.cpp)
target_link_libraries(render3d_probe PRIVATE render3d_test_scenes)

# The GL-free tests always; those that render only when the GL module is built.
set(render3d_test_sources test_linalg.cpp test_shapes.cpp test_tube.cpp test_camera.cpp
    test_frame.cpp test_heap.cpp)
if(quartic_render3d_gl_BUILT)
  list(APPEND render3d_test_sources test_render.cpp test_process.cpp test_memory.cpp)
  set(render3d_module $<TARGET_FILE:quartic_render3d_gl>)
endif()
add_executable(render3d_tests ${render3d_test_sources})
target_link_libraries(render3d_tests PRIVATE render3d_test_scenes quartic_test_support catch_main Catch2::Catch2)
target_compile_definitions(render3d_tests PRIVATE
  RENDER3D_PROBE="$<TARGET_FILE:render3d_probe>"
  RENDER3D_MODULE="${render3d_module}"
  INSTALL_BINDIR="${CMAKE_INSTALL_BINDIR}" INSTALL_MODULEDIR="${QUARTIC_INSTALL_MODULEDIR}")
add_dependencies(render3d_tests render3d_probe)
# Under AddressSanitizer (QUARTIC_SANITIZE) freed memory waits in its quarantine, so
# resident memory grows (84 MB over 180 frames) whatever the code does: the
# [resident-memory] bounds are checked in the other builds only; so is [allocator] (glibc's
# malloc settings, which the sanitizer's allocator ignores).
if(QUARTIC_SANITIZE)
  quartic_discover_tests(render3d_tests TEST_SPEC "~[resident-memory]~[allocator]")
else()
  quartic_discover_tests(render3d_tests)
endif()
