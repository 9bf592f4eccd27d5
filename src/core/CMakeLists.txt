# SPDX-License-Identifier: BSD-3-Clause
# The mathematics: Boost only (no Cairo, no YAML, no I/O). Its objects, compiled once,
# make two libraries (docs/design.md §1, "Installed files"): quartic_core, the static
# archive every layer and test of this tree links, and libquartic, the shared library that
# `install` puts beside the public headers, the CMake package and quartic.pc.
add_library(quartic_core_objects OBJECT
  elliptic.cpp
  taxonomy.cpp
  spectral.cpp
  series.cpp
  separatrix.cpp
  motion.cpp
  rk4.cpp
  rigid_body.cpp
  spectrum_fit.cpp
  spacecraft_setup.cpp
  body_spectrum.cpp
  body_family.cpp
  harmonic_map.cpp
  flip_timing.cpp
  grid.cpp
  attitude.cpp
  polhode.cpp
  shapes.cpp
  wick.cpp
  jacobi.cpp
  pendulum.cpp
  resonance.cpp
  inertia_modulation.cpp
)
quartic_layer(quartic_core_objects core)
target_link_libraries(quartic_core_objects PUBLIC Boost::headers)
# PIC for the shared library; without semantic interposition g++ inlines and optimises
# calls inside the core as it does for the executable's -fPIE code.
set_target_properties(quartic_core_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(quartic_core_objects PRIVATE -fno-semantic-interposition)
# Only what the public headers mark QUARTIC_API is exported from libquartic; everything
# else (core/detail, Boost's and the standard library's instantiations) stays inside it.
set_target_properties(quartic_core_objects PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

# The include root a consumer sees installed: <quartic/core/NAME.hpp> (this directory),
# <quartic/quartic.hpp> (all of them), <quartic/version.hpp> and <quartic/export.hpp>
# (QUARTIC_API), the last three generated. In the build tree it is build/include, with a
# link to this directory; the tree's own code keeps its "core/NAME.hpp" (quartic_layer).
set(include_root ${PROJECT_BINARY_DIR}/include)
if(NOT EXISTS ${include_root}/quartic/core)
  file(MAKE_DIRECTORY ${include_root}/quartic)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${include_root}/quartic/core SYMBOLIC)
endif()
target_include_directories(quartic_core_objects PUBLIC $<BUILD_INTERFACE:${include_root}>)
file(GLOB public_headers RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS *.hpp)
list(SORT public_headers)
list(TRANSFORM public_headers REPLACE "(.+)" "#include <quartic/core/\\1>")
list(JOIN public_headers "\n" QUARTIC_PUBLIC_INCLUDES)
configure_file(quartic.hpp.in ${include_root}/quartic/quartic.hpp @ONLY)
configure_file(version.hpp.in ${include_root}/quartic/version.hpp @ONLY)

add_library(quartic_core STATIC $<TARGET_OBJECTS:quartic_core_objects>)
add_library(quartic::core ALIAS quartic_core)
quartic_layer(quartic_core core)
target_include_directories(quartic_core PUBLIC ${include_root})
target_link_libraries(quartic_core PUBLIC Boost::headers)

# libquartic.so.MAJOR.MINOR.PATCH, SONAME libquartic.so.MAJOR.MINOR: before 1.0 a minor
# release may change the ABI (the headers' structs are the interface), as the package's
# version check (SameMinorVersion) says. The public headers include no Boost header, so
# a consumer needs neither Boost nor the private core/detail headers.
add_library(quartic_core_shared SHARED $<TARGET_OBJECTS:quartic_core_objects>)
set_target_properties(quartic_core_shared PROPERTIES
  OUTPUT_NAME quartic
  EXPORT_NAME core
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(quartic_core_shared INTERFACE
  $<BUILD_INTERFACE:${include_root}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# At least C++20 for consumers, who may choose a later one (quartic.pc names none).
target_compile_features(quartic_core_shared INTERFACE cxx_std_20)
include(GenerateExportHeader)
generate_export_header(quartic_core_shared BASE_NAME QUARTIC EXPORT_MACRO_NAME QUARTIC_API
                       EXPORT_FILE_NAME ${include_root}/quartic/export.hpp)
# Self-contained, as the modules are; not under QUARTIC_FUZZ, whose sanitizer runtimes are
# the executable's.
if(NOT QUARTIC_FUZZ)
  target_link_options(quartic_core_shared PRIVATE -Wl,--no-undefined)
endif()
# Of what QUARTIC_API leaves visible, only quartic::core's own (libquartic.map).
set(version_script ${CMAKE_CURRENT_SOURCE_DIR}/libquartic.map)
target_link_options(quartic_core_shared PRIVATE -Wl,--version-script=${version_script})
set_target_properties(quartic_core_shared PROPERTIES LINK_DEPENDS ${version_script})

# The library and its SONAME link in libquartic0, the rest in libquartic-dev (cmake/package.cmake).
set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME libquartic-dev)
install(TARGETS quartic_core_shared EXPORT quartic-targets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT libquartic0
                NAMELINK_COMPONENT libquartic-dev)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/quartic/core
        FILES_MATCHING PATTERN "*.hpp" PATTERN detail EXCLUDE)
install(FILES ${include_root}/quartic/quartic.hpp ${include_root}/quartic/version.hpp
              ${include_root}/quartic/export.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/quartic)

# find_package(quartic CONFIG) -> quartic::core, relocatable (the prefix is found from
# the package's own directory), and quartic.pc likewise through ${pcfiledir}.
include(CMakePackageConfigHelpers)
set(package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/quartic)
install(EXPORT quartic-targets NAMESPACE quartic:: DESTINATION ${package_dir})
configure_package_config_file(quartic-config.cmake.in quartic-config.cmake
                              INSTALL_DESTINATION ${package_dir})
write_basic_package_version_file(quartic-config-version.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/quartic-config.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/quartic-config-version.cmake
        DESTINATION ${package_dir})

cmake_path(ABSOLUTE_PATH CMAKE_INSTALL_LIBDIR BASE_DIRECTORY ${CMAKE_INSTALL_PREFIX}
           OUTPUT_VARIABLE libdir)
file(RELATIVE_PATH QUARTIC_PC_PREFIX ${libdir}/pkgconfig ${CMAKE_INSTALL_PREFIX})
configure_file(quartic.pc.in quartic.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/quartic.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
