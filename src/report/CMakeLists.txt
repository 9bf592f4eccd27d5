# SPDX-License-Identifier: BSD-3-Clause
# Experiments: YAML loading and validation, the figure kinds, figure builders, writers,
# report assembly.

# The starter experiments, compiled in. The script runs at every build and rewrites
# starters.cpp only when the text differs, so an edited starter is always rebuilt into
# the program, whatever its timestamp (a restored older file included).
file(GLOB QUARTIC_STARTERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/templates/starter-*.yaml)
list(SORT QUARTIC_STARTERS)
set(QUARTIC_STARTERS_CPP ${CMAKE_CURRENT_BINARY_DIR}/starters.cpp)
add_custom_target(quartic_starters
  COMMAND ${CMAKE_COMMAND} "-DSTARTERS=${QUARTIC_STARTERS}" -DOUTPUT=${QUARTIC_STARTERS_CPP}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_starters.cmake
  BYPRODUCTS ${QUARTIC_STARTERS_CPP}
  COMMENT "Embedding the starter experiments"
  VERBATIM)

# A kind is a folder, kinds/KIND/ (docs/design.md §1): its sources are found, not listed.
file(GLOB QUARTIC_KIND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/kinds/*/*.cpp)
list(SORT QUARTIC_KIND_SOURCES)

add_library(quartic_report STATIC
  ${QUARTIC_KIND_SOURCES}
  json.cpp
  diagnostics.cpp
  yaml_text.cpp
  yaml_node.cpp
  yaml_tree.cpp
  map_reader.cpp
  experiment.cpp
  style_file.cpp
  pipeline.cpp
  layout_warnings.cpp
  run.cpp
  html.cpp
  rich_text.cpp
  provenance.cpp
  recipe.cpp
  sha256.cpp
  kinds/readers.cpp
  kinds/key_table.cpp
  kinds/quartic_case.cpp
  kinds/registry.cpp
  kinds/work.cpp
  ${QUARTIC_STARTERS_CPP}
  figures/builders.cpp
  figures/samples.cpp
  figures/text.cpp
  figures/frame.cpp
  figures/rk4_check.cpp
  figures/data_json.cpp
  figures/view3d.cpp
)
add_library(quartic::report ALIAS quartic_report)
add_dependencies(quartic_report quartic_starters)
quartic_layer(quartic_report report)
# fmt is in public headers (kinds/readers.hpp); yaml-cpp only in sources.
target_link_libraries(quartic_report PUBLIC quartic::core quartic::plot quartic::render3d quartic::util fmt::fmt PRIVATE yaml-cpp quartic::video quartic::io)
# recipe.cpp: zlib's CRC-32 for PNG chunks, nlohmann's SAX parser for the JSON.
target_link_libraries(quartic_report PRIVATE ZLIB::ZLIB nlohmann_json::nlohmann_json)
# SHA-256 (sha256.cpp) from GLib, which Pango already brings.
pkg_check_modules(GLIB REQUIRED IMPORTED_TARGET glib-2.0)
target_link_libraries(quartic_report PRIVATE PkgConfig::GLIB)
target_compile_definitions(quartic_report PRIVATE QUARTIC_REPORT_VERSION="${PROJECT_VERSION}")
# Linked into the Python module, a shared object (docs/design.md §3, "The Python module").
set_target_properties(quartic_report PROPERTIES POSITION_INDEPENDENT_CODE ON)
