# SPDX-License-Identifier: BSD-3-Clause
# Catch2's main, compiled once and linked into every test executable.
add_library(catch_main OBJECT catch_main.cpp)
target_link_libraries(catch_main PUBLIC Catch2::Catch2 quartic::warnings)

# Each TEST_CASE becomes one ctest test, run by name. `-w NoTests` fails a name that
# matches no test case (a ';' in a name splits it in two for CMake, and both halves would
# otherwise pass having run nothing). A test case tagged [3d] needs the 3D module and one
# tagged [mp4] the MP4 module: it carries the ctest label 3d, mp4 or 3d-mp4 (`ctest -LE
# '3d|mp4'` leaves them out), and a build without the module does not register it
# (docs/design.md §1, "Build options"). TEST_SPEC narrows every group further.
function(quartic_discover_tests target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "TEST_SPEC" "PROPERTIES")
  catch_discover_tests(${target} TEST_SPEC "${arg_TEST_SPEC}~[3d]~[mp4]" EXTRA_ARGS -w NoTests
                       PROPERTIES ${arg_PROPERTIES})
  set(groups)
  if(quartic_render3d_gl_BUILT)
    list(APPEND groups "3d:[3d]~[mp4]")
  endif()
  if(quartic_video_mp4_BUILT)
    list(APPEND groups "mp4:[mp4]~[3d]")
  endif()
  if(quartic_render3d_gl_BUILT AND quartic_video_mp4_BUILT)
    list(APPEND groups "3d-mp4:[3d][mp4]")  # one label, which -L 3d and -L mp4 both match
  endif()
  foreach(group IN LISTS groups)
    string(REPLACE ":" ";" group "${group}")
    list(GET group 0 label)
    list(GET group 1 spec)
    catch_discover_tests(${target} TEST_SPEC "${arg_TEST_SPEC}${spec}" EXTRA_ARGS -w NoTests
                         PROPERTIES ${arg_PROPERTIES} LABELS ${label})
  endforeach()
endfunction()

set(QUARTIC_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)

# The core's tests in every build; those of the layers above it with them, and the
# command's, the module's and the installed files' with the command (they run it).
add_subdirectory(support)
add_subdirectory(core)
if(QUARTIC_BUILD_LAYERS)
  add_subdirectory(plot)
  add_subdirectory(io)
  add_subdirectory(render3d)
  add_subdirectory(video)
  add_subdirectory(report)
  add_subdirectory(api)
endif()
if(QUARTIC_BUILD_CLI)
  add_subdirectory(cli)
  if(QUARTIC_PYTHON_MODULE)
    add_subdirectory(python)
  endif()
  # The installed program and library are a normal build's: a sanitized libquartic would
  # need the sanitizer's runtime loaded first in every program linking it.
  if(NOT QUARTIC_SANITIZE)
    add_subdirectory(install)
  endif()
endif()
