# The mathematics: Boost only (no Cairo, no YAML, no I/O).
add_library(quartic_core STATIC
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
)
add_library(quartic::core ALIAS quartic_core)
quartic_layer(quartic_core core)
target_link_libraries(quartic_core PUBLIC Boost::headers)
