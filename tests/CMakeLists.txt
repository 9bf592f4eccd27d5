# SPDX-License-Identifier: BSD-3-Clause
# Catch2's main, compiled once and linked into every test executable.
add_library(catch_main OBJECT catch_main.cpp)
target_link_libraries(catch_main PUBLIC Catch2::Catch2 quartic::warnings)

# Each TEST_CASE becomes one ctest test, run by name. `-w NoTests` fails a name that
# matches no test case (a ';' in a name splits it in two for CMake, and both halves would
# otherwise pass having run nothing).
function(quartic_discover_tests target)
  catch_discover_tests(${target} EXTRA_ARGS -w NoTests ${ARGN})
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
