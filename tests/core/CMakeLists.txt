# SPDX-License-Identifier: BSD-3-Clause
add_executable(core_tests
  test_elliptic.cpp
  test_taxonomy.cpp
  test_spectral.cpp
  test_series.cpp
  test_separatrix.cpp
  test_motion.cpp
  test_rk4.cpp
  test_rigid_body.cpp
  test_spectrum_fit.cpp
  test_spacecraft_setup.cpp
  test_body_spectrum.cpp
  test_body_family.cpp
  test_harmonic_map.cpp
  test_flip_timing.cpp
  test_grid.cpp
  test_attitude.cpp
  test_polhode.cpp
  test_shapes.cpp
  test_wick.cpp
  test_pendulum.cpp
  test_reference_table.cpp
  test_resonance.cpp
  test_inertia_modulation.cpp
  test_version.cpp
)
target_link_libraries(core_tests PRIVATE quartic_core quartic_test_support catch_main Catch2::Catch2)
target_compile_definitions(core_tests PRIVATE QUARTIC_TEST_DATA="${QUARTIC_TEST_DATA}"
                                              QUARTIC_PROJECT_VERSION="${PROJECT_VERSION}")
quartic_discover_tests(core_tests)

# libquartic's dynamic symbols: the API the headers mark QUARTIC_API, nothing else.
add_test(NAME "core: libquartic exports the marked API only"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_exports.sh $<TARGET_FILE:quartic_core_shared>
                 ${PROJECT_SOURCE_DIR}/src/core)
