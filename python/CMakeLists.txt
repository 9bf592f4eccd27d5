# SPDX-License-Identifier: BSD-3-Clause
# The Python module `quartic` (docs/design.md §3, "The Python module"): the command layer
# (src/api) for Debian's python3, numpy arrays in and out. Built when Python's headers and
# pybind11 (pybind11-dev) are found, else skipped.
# Not in the sanitized or fuzzing builds: python3 is not built with the sanitizers, whose
# runtime must be the first library a process loads.
if(QUARTIC_SANITIZE OR QUARTIC_FUZZ)
  message(STATUS "quartic Python module: skipped in the sanitizer and fuzzing builds")
  set(QUARTIC_PYTHON_MODULE OFF PARENT_SCOPE)
  return()
endif()
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  # Debian's python3 (python3-numpy, python3-pytest), not another one first on PATH.
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 CONFIG)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "quartic Python module: skipped (needs python3-dev and pybind11-dev)")
  set(QUARTIC_PYTHON_MODULE OFF PARENT_SCOPE)
  return()
endif()
set(QUARTIC_PYTHON_MODULE ON PARENT_SCOPE)
set(QUARTIC_PYTHON ${Python3_EXECUTABLE} PARENT_SCOPE)  # the tests' interpreter
# What its Debian package, python3-quartic, depends on (cmake/package.cmake): this python3's
# ABI, numpy.
math(EXPR next_minor "${Python3_VERSION_MINOR} + 1")
set(QUARTIC_PYTHON_DEB_DEPENDS
    "python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}), python3 (<< ${Python3_VERSION_MAJOR}.${next_minor}), python3-numpy"
    PARENT_SCOPE)

# A shared object links the static layers, so each of them is position-independent code
# (its own POSITION_INDEPENDENT_CODE: Debian GCC's default PIE objects cannot go into a .so).

# NO_EXTRAS: no LTO or stripping (minutes of link time on two cores for nothing measured).
pybind11_add_module(quartic_python MODULE NO_EXTRAS module.cpp convert.cpp figure.cpp)
set_target_properties(quartic_python PROPERTIES OUTPUT_NAME quartic
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(quartic_python PRIVATE quartic::api quartic::plugin quartic::util quartic::warnings
                      ${CMAKE_DL_LIBS})
target_include_directories(quartic_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME python3-quartic)  # its Debian package's
# Where Debian's python3 finds packages of the system (/usr/lib/python3/dist-packages
# under the /usr prefix of the Debian package).
set(QUARTIC_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Install directory of the Python module, relative to the prefix")
install(TARGETS quartic_python LIBRARY DESTINATION ${QUARTIC_PYTHON_INSTALL_DIR})
# Its types for mypy and editors: a stub-only package (PEP 561), beside the module in the
# build tree too.
configure_file(quartic-stubs/__init__.pyi quartic-stubs/__init__.pyi COPYONLY)
install(FILES quartic-stubs/__init__.pyi DESTINATION ${QUARTIC_PYTHON_INSTALL_DIR}/quartic-stubs)
# The 3D and MP4 modules, relative to the installed module (plugin::set_home): python3 is
# the executable, so the command's bindir-relative place does not apply.
file(RELATIVE_PATH modules_from_python ${CMAKE_INSTALL_PREFIX}/${QUARTIC_PYTHON_INSTALL_DIR}
     ${CMAKE_INSTALL_PREFIX}/${QUARTIC_INSTALL_MODULEDIR})
target_compile_definitions(quartic_python PRIVATE
  QUARTIC_MODULE_DIR_FROM_PYTHON="${modules_from_python}")

# What a wheel holds (setup.py, docs/design.md §3, "The Python module"): the module, then
# the 3D and MP4 modules it loads, one path a line.
set(wheel_files "$<TARGET_FILE:quartic_python>")
foreach(module quartic_render3d_gl quartic_video_mp4)
  if(TARGET ${module})
    string(APPEND wheel_files "\n$<TARGET_FILE:${module}>")
  endif()
endforeach()
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/wheel-files.txt CONTENT "${wheel_files}\n")
