# SPDX-License-Identifier: BSD-3-Clause
# Output files (docs/design.md §1): atomic sets in a directory's staging directory,
# directory locks, the signal cleanup. Knows nothing of figures; fmt only.
add_library(quartic_io STATIC
  output_directory.cpp
  detail/cleanup.cpp
)
add_library(quartic::io ALIAS quartic_io)
quartic_layer(quartic_io io)
target_link_libraries(quartic_io PRIVATE fmt::fmt)
# Linked into the Python module, a shared object (docs/design.md §3, "The Python module").
set_target_properties(quartic_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
