# SPDX-License-Identifier: BSD-3-Clause
# The command layer (docs/design.md §3, "The command layer"): each command's argument
# checks, computation and result, shared by the command line and the Python module.
add_library(quartic_api STATIC
  arguments.cpp
  equation.cpp
  params.cpp
  solve.cpp
  spacecraft.cpp
  attitude.cpp
  pendulum.cpp
  figure.cpp
  run.cpp
  environment.cpp
  detail/require_finite.cpp
  detail/body.cpp
)
add_library(quartic::api ALIAS quartic_api)
quartic_layer(quartic_api api)
target_link_libraries(quartic_api PUBLIC quartic::report fmt::fmt PRIVATE quartic::io)
# Linked into the Python module, a shared object (docs/design.md §3, "The Python module").
set_target_properties(quartic_api PROPERTIES POSITION_INDEPENDENT_CODE ON)
