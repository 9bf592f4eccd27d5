# SPDX-License-Identifier: BSD-3-Clause
# tests for python/: pytest under Debian's python3, one ctest per file, the built module
# on PYTHONPATH and the command in QUARTIC_REPORT_BIN to compare against.
# A file that runs a 3D experiment needs the 3D module (label 3d), one that also writes an
# MP4 both modules (label 3d-mp4); a build without them does not register it.
set(python_needs_environment 3d)
set(python_needs_concurrency 3d-mp4)
set(python_needs_figure 3d)
foreach(name numbers errors leak run notebook environment concurrency attitude pendulum figure setup)
  set(label ${python_needs_${name}})
  if((label MATCHES "3d" AND NOT quartic_render3d_gl_BUILT) OR
     (label MATCHES "mp4" AND NOT quartic_video_mp4_BUILT))
    continue()
  endif()
  add_test(NAME python_${name}
           COMMAND ${QUARTIC_PYTHON} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py)
  set_tests_properties(python_${name} PROPERTIES LABELS python ENVIRONMENT
    "PYTHONPATH=$<TARGET_FILE_DIR:quartic_python>;QUARTIC_REPORT_BIN=$<TARGET_FILE:quartic-report>")
  if(label)
    set_tests_properties(python_${name} PROPERTIES LABELS ${label})
  endif()
endforeach()
# The Ctrl-C test measures how soon KeyboardInterrupt comes: alone, so that another test's
# load does not stand between the signal and the run's next check.
if(TEST python_concurrency)
  set_tests_properties(python_concurrency PROPERTIES RUN_SERIAL TRUE)
endif()
# pip and build from a copy of the source (a build of its own, minutes): label slow, so
# that `ctest -LE slow` leaves it out. Its copy and build stay under this directory, where
# ccache serves their compiles from one run to the next.
# The wheel carries both modules, so it is tested only where both are built.
if(quartic_render3d_gl_BUILT AND quartic_video_mp4_BUILT)
  add_test(NAME python_wheel
           COMMAND ${QUARTIC_PYTHON} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_wheel.py)
  set_tests_properties(python_wheel PROPERTIES LABELS "python;slow" TIMEOUT 3600
    RESOURCE_LOCK python_wheel ENVIRONMENT
    "QUARTIC_WHEEL_WORK=${CMAKE_CURRENT_BINARY_DIR}/wheel;QUARTIC_REPORT_BIN=$<TARGET_FILE:quartic-report>")
endif()
