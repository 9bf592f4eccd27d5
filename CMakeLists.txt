# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.22)
project(quartic-report VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Release unless chosen otherwise: a cache default, so the choice shows in the cache.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Debug, Release, RelWithDebInfo or MinSizeRel" FORCE)
endif()

# compile_commands.json in the build directory, for clangd and clang-tidy, unless turned
# off (the generators create the cache entry empty).
if("${CMAKE_EXPORT_COMPILE_COMMANDS}" STREQUAL "")
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON CACHE BOOL "Write compile_commands.json" FORCE)
endif()

# The project's warnings, for its own targets only (linked PRIVATE by each).
add_library(quartic_warnings INTERFACE)
add_library(quartic::warnings ALIAS quartic_warnings)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(quartic_warnings INTERFACE -Wall -Wextra -Wpedantic)
endif()

# quartic_layer(TARGET LAYER): TARGET's headers are included as "LAYER/...", from an include
# root holding only that layer (a link to src/LAYER in the build tree). Another layer's
# headers are reachable only by linking its library, so the build enforces the direction
# of dependency {cli, python} -> api -> report -> {core, plot, render3d}, with util (header
# only, an INTERFACE library) beside them all.
function(quartic_layer target layer)
  set(root ${PROJECT_BINARY_DIR}/layers/${layer})
  if(NOT EXISTS ${root}/${layer})
    file(MAKE_DIRECTORY ${root})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src/${layer} ${root}/${layer} SYMBOLIC)
  endif()
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")  # no sources to warn about: only its users'
    target_include_directories(${target} INTERFACE ${root})
    return()
  elseif(type STREQUAL "EXECUTABLE" OR type STREQUAL "MODULE_LIBRARY")
    target_include_directories(${target} PRIVATE ${root})
  else()
    target_include_directories(${target} PUBLIC ${root})
  endif()
  target_link_libraries(${target} PRIVATE quartic::warnings)
endfunction()

include(cmake/module.cmake)

# AddressSanitizer + UBSan over everything built here, the dlopened modules included
# (`make sanitize`, docs/design.md §4); undefined behaviour aborts, so it fails a test.
option(QUARTIC_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(QUARTIC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# A libFuzzer target over experiment loading (tests/fuzz, `make fuzz`; clang only). Every
# library is instrumented for coverage and sanitized; the normal build is unaffected.
option(QUARTIC_FUZZ "Build the libFuzzer targets of tests/fuzz (clang)" OFF)
if(QUARTIC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "QUARTIC_FUZZ needs clang (CMAKE_CXX_COMPILER=clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# What is built (docs/design.md §1, "Build options"). The core needs Boost alone; the
# command and the Python module need the layers above it, and with them fmt, yaml-cpp,
# Cairo, Pango, libpng, libdeflate, zlib and nlohmann-json. The 3D and MP4 modules are built when
# their option is on and OSMesa (libav*) is found; without one a run that needs it exits 1
# naming what the build lacked, and the tests that need it are not registered.
option(QUARTIC_BUILD_CLI "The quartic-report command" ON)
option(QUARTIC_BUILD_3D "The OSMesa module for 3D panels (when OSMesa is found)" ON)
option(QUARTIC_BUILD_VIDEO "The libav* module for MP4 animations (when libav* is found)" ON)
option(QUARTIC_BUILD_PYTHON "The Python module (when python3-dev and pybind11-dev are found)" ON)
option(QUARTIC_BUILD_TESTS "The tests (Catch2, ctest)" ON)
option(QUARTIC_BUILD_BENCHMARKS "The benchmarks (when Google Benchmark is found)" ON)
set(QUARTIC_BUILD_LAYERS OFF)
if(QUARTIC_BUILD_CLI OR QUARTIC_BUILD_PYTHON)
  set(QUARTIC_BUILD_LAYERS ON)
endif()

# Hardened as Debian builds its packages (dpkg-buildflags, lintian's hardening checks): the
# checked variants of the C library's string and memory functions, and a relocation table
# made read-only before main (full RELRO). Not under the sanitizers, which replace those
# functions themselves; not at -O0, where _FORTIFY_SOURCE does nothing but warn.
option(QUARTIC_HARDEN "Build with -D_FORTIFY_SOURCE=2 and -Wl,-z,relro,-z,now" ON)
if(QUARTIC_HARDEN AND NOT QUARTIC_SANITIZE AND NOT QUARTIC_FUZZ)
  add_compile_definitions($<$<NOT:$<CONFIG:Debug>>:_FORTIFY_SOURCE=2>)
  add_link_options(-Wl,-z,relro,-z,now)
endif()

find_package(Boost 1.74 REQUIRED)
if(QUARTIC_BUILD_LAYERS)
  find_package(fmt REQUIRED)
  find_package(yaml-cpp REQUIRED)
  find_package(ZLIB REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-pdf cairo-png cairo-svg)
  pkg_check_modules(PANGOCAIRO REQUIRED IMPORTED_TARGET pangocairo)
  pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
  pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
endif()
if(QUARTIC_BUILD_CLI)
  find_package(CLI11 REQUIRED)
endif()

# Where `install` puts things (docs/design.md §1, "Installed files"): GNUInstallDirs' places,
# and the dlopened modules in a directory of their own under the library directory.
# On a multiarch system (Debian) the libraries go to lib/TRIPLET under any prefix, as
# GNUInstallDirs does for /usr: the Debian packages' place, which the loader, pkg-config and
# CMake also search under /usr/local. Replaces GNUInstallDirs' own default, lib, in a cache
# made before; any other choice stays.
if(CMAKE_LIBRARY_ARCHITECTURE AND EXISTS /etc/debian_version
   AND (NOT DEFINED CMAKE_INSTALL_LIBDIR OR CMAKE_INSTALL_LIBDIR STREQUAL "lib"))
  set(CMAKE_INSTALL_LIBDIR lib/${CMAKE_LIBRARY_ARCHITECTURE}
      CACHE PATH "Object code libraries (LIBDIR)" FORCE)
endif()
include(GNUInstallDirs)
set(QUARTIC_INSTALL_MODULEDIR ${CMAKE_INSTALL_LIBDIR}/quartic-report)
set(QUARTIC_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/quartic-report)

# Install components, one per Debian package (cmake/package.cmake): the command's unless a
# directory names another (src/core: libquartic0 and libquartic-dev; python: python3-quartic).
set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME quartic-report)
# Directories 0755 whatever the umask, so that a package's bytes do not depend on it.
set(CMAKE_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ
    GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

# Layers, one direction of dependency: {cli, python} -> api -> report -> {core, plot, render3d};
# util beside them all.
add_subdirectory(src/core)
if(QUARTIC_BUILD_LAYERS)
  add_subdirectory(src/util)
  add_subdirectory(src/plot)
  add_subdirectory(src/io)
  add_subdirectory(src/plugin)
  add_subdirectory(src/render3d)
  add_subdirectory(src/video)
  add_subdirectory(src/report)
  add_subdirectory(src/api)
endif()
if(QUARTIC_BUILD_CLI)
  add_subdirectory(src/cli)
endif()
set(QUARTIC_PYTHON_MODULE OFF)
if(QUARTIC_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# The style sheet, the schema reference and the starters (also compiled into `new`), the
# man page, the documents and the library's example.
if(QUARTIC_BUILD_CLI)
  install(DIRECTORY templates/ DESTINATION ${QUARTIC_INSTALL_DATADIR})
  configure_file(man/quartic-report.1.in quartic-report.1 @ONLY)
  # Compressed as Debian's man pages are; -n leaves out the name and time, so the bytes are
  # the same on every configure.
  execute_process(COMMAND gzip -9nkf quartic-report.1 WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
                  COMMAND_ERROR_IS_FATAL ANY)
  install(FILES ${PROJECT_BINARY_DIR}/quartic-report.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()
install(FILES README.md docs/design.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY examples/consumer examples/python DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples)

if(QUARTIC_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 2 REQUIRED)
  include(Catch)
  add_subdirectory(tests)
endif()

if(QUARTIC_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# quartic-bench-run times the command, so the benchmarks come with it.
if(QUARTIC_BUILD_BENCHMARKS AND QUARTIC_BUILD_CLI)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()

# `make package`: the Debian package of everything installed above, every component.
include(cmake/package.cmake)
